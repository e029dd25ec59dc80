# sky::core — physics, units, scene state and the CPU reference integrator. glm (and Boost.Math for
# the reference's quadrature) only.
add_library(sky_core
  atmosphere.cpp
  geometry.cpp
  reference_integrator.cpp
  scene_fields.cpp
  terrain.cpp
)
add_library(sky::core ALIAS sky_core)
target_include_directories(sky_core PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(sky_core PUBLIC glm::glm PRIVATE Boost::headers)
