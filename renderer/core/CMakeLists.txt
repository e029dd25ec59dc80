# sky::core — physics, units, scene state, the CPU reference integrator and the path tracer. glm
# (and Boost.Math for the reference's quadrature, std::thread for the path tracer) only.
add_library(sky_core
  atmosphere.cpp
  exposure.cpp
  geometry.cpp
  path_tracer.cpp
  reference_integrator.cpp
  scene_fields.cpp
  sky_irradiance.cpp
  sky_regions.cpp
  sun_arc.cpp
  sun_disk.cpp
  terrain.cpp
  terrain_lod.cpp
  terrain_shadow.cpp
  terrain_albedo.cpp
  tone_map.cpp
)
add_library(sky::core ALIAS sky_core)
target_include_directories(sky_core PUBLIC "${PROJECT_SOURCE_DIR}")
find_package(Threads REQUIRED)
target_link_libraries(sky_core PUBLIC glm::glm PRIVATE Boost::headers Threads::Threads)
