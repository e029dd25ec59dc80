# Tests by layer, labelled for ctest -L: core, presets, ui, cli, layering, gl, gui (the editor under xvfb-run),
# fuzz (the libFuzzer targets for a bounded time, where clang is installed).
include(GoogleTest)

# GL tests skip (exit 77, or this output from skyeditor) when no OpenGL context can be made. With
# SKY_REQUIRE_GL=1 in the environment when the tree is configured (scripts/build.sh configures on every
# build; .ci/run sets it) they fail instead: the gtest main exits 1, and the CLI tests get no skip pattern.
if("$ENV{SKY_REQUIRE_GL}" STREQUAL "1")
  set(SKY_GL_SKIP_OUTPUT "")
else()
  set(SKY_GL_SKIP_OUTPUT "no OpenGL context")
endif()

function(sky_add_gtest name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(presets)
add_subdirectory(cli)
add_subdirectory(app)
add_subdirectory(layering)
add_subdirectory(ui)
add_subdirectory(support)
add_subdirectory(gl)
add_subdirectory(renderer)
add_subdirectory(gui)
add_subdirectory(fuzz)
