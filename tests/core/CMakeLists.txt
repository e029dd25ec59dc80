sky_add_gtest(core_tests core
  geometry_test.cpp
  phase_test.cpp
  transmittance_test.cpp
  single_scattering_test.cpp
  extreme_test.cpp
  terrain_test.cpp
  terrain_lod_test.cpp
  terrain_shadow_test.cpp
  terrain_albedo_test.cpp
  path_tracer_test.cpp
  sun_arc_test.cpp
  sky_irradiance_test.cpp
  sky_regions_test.cpp
  sun_disk_test.cpp
  exposure_test.cpp
)
target_link_libraries(core_tests PRIVATE sky::core Boost::headers)
