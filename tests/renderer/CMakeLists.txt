# Renderer tests (label gl): the GPU raymarch and the LUT method against the CPU reference, convergence,
# robustness, image properties, LUT caching and variants, the terrain pass and the shaded ground, golden
# images of the built-ins, the terrain silhouette filter, on the headless context of tests/gl (exit 77, skipped, when none can be made).
add_executable(sky_renderer_tests
  exposure_test.cpp
  lut_test.cpp
  multiple_scattering_test.cpp
  reference_support.cpp
  shader_interface_test.cpp
  sky_renderer_test.cpp
  terrain_test.cpp
  golden_test.cpp
  antialias_test.cpp
  sky_regions_test.cpp
  stiff_media_test.cpp
  sky_irradiance_lut_test.cpp
  terrain_shadow_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/gl/gl_test_main.cpp
)
target_link_libraries(sky_renderer_tests PRIVATE sky::renderer sky::presets sky_test_support GTest::gmock GTest::gtest)
target_compile_definitions(sky_renderer_tests PRIVATE
  SKY_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  SKY_GOLDEN_DIFF_DIR="${CMAKE_CURRENT_BINARY_DIR}/golden-diff")
gtest_discover_tests(sky_renderer_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl SKIP_RETURN_CODE 77)
# Again with Mesa capped at GL 3.3 (prefix gl33.), the version the renderer targets.
gtest_discover_tests(sky_renderer_tests TEST_PREFIX gl33. EXTRA_ARGS --emulate-gl33 DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS gl SKIP_RETURN_CODE 77)

# The terrain's level-of-detail silhouettes against a fine reference grid: CPU only (label core), once.
add_executable(terrain_silhouette_tests terrain_silhouette_test.cpp)
target_link_libraries(terrain_silhouette_tests PRIVATE sky::renderer sky::presets GTest::gtest GTest::gtest_main)
gtest_discover_tests(terrain_silhouette_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
