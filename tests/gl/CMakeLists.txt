# GL tests (label gl) on a headless EGL context. The binary exits 77 when no context can be made, which
# ctest reports as skipped; listing the tests (discovery at build time) needs no context. Each test also
# runs with --emulate-gl33 (prefix gl33.), which caps Mesa at GL 3.3 without KHR_debug or direct state access.
add_executable(sky_gl_tests
  context_test.cpp
  gl_test_main.cpp
  gpu_timer_test.cpp
  handle_test.cpp
  program_test.cpp
  render_test.cpp
)
target_link_libraries(sky_gl_tests PRIVATE sky::gl GTest::gmock GTest::gtest)

gtest_discover_tests(sky_gl_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl SKIP_RETURN_CODE 77)
gtest_discover_tests(sky_gl_tests TEST_PREFIX gl33. EXTRA_ARGS --emulate-gl33 DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS gl SKIP_RETURN_CODE 77)
