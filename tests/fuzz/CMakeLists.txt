# Fuzzing (docs/cli.md, "Limits"): the regression replay (a gtest, label presets, under g++ and the
# sanitizer build) and, where clang++ is installed, the libFuzzer targets of tests/fuzz/project
# built in a sub-configuration by a ctest fixture and each run for a bounded time on the seed corpus
# (label fuzz; Release stage only: the targets carry their own AddressSanitizer and UBSan).
sky_add_gtest(fuzz_replay_tests presets fuzz_replay_test.cpp)
target_link_libraries(fuzz_replay_tests PRIVATE sky::editor_script sky::presets)
target_compile_definitions(fuzz_replay_tests PRIVATE SKY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

set(SKY_FUZZ_SECONDS 10 CACHE STRING "Seconds each fuzz target runs in ctest -L fuzz")
find_program(SKY_CLANGXX NAMES clang++ clang++-14)
if(NOT SKY_CLANGXX)
  message(STATUS "clang++ not found: the fuzz tests (ctest -L fuzz) are not added (scripts/install_deps.sh installs clang)")
elseif(SKY_SANITIZE)
  message(STATUS "sanitizer build: the fuzz tests run in the Release build only")
else()
  set(fuzz_build "${CMAKE_BINARY_DIR}/fuzz")
  add_test(NAME fuzz.build
           COMMAND sh -c "\"${CMAKE_COMMAND}\" -S \"${CMAKE_CURRENT_SOURCE_DIR}/project\" -B \"${fuzz_build}\" -G Ninja -DCMAKE_CXX_COMPILER=\"${SKY_CLANGXX}\" >/dev/null && \"${CMAKE_COMMAND}\" --build \"${fuzz_build}\" -- -j2")
  set_tests_properties(fuzz.build PROPERTIES FIXTURES_SETUP sky_fuzz LABELS fuzz TIMEOUT 900)
  set(seeds_preset "${CMAKE_CURRENT_SOURCE_DIR}/corpus/preset" "${PROJECT_SOURCE_DIR}/resources/presets"
                   "${PROJECT_SOURCE_DIR}/tests/presets/corpus" "${CMAKE_CURRENT_SOURCE_DIR}/regressions/preset")
  set(seeds_override "${CMAKE_CURRENT_SOURCE_DIR}/corpus/override" "${CMAKE_CURRENT_SOURCE_DIR}/regressions/override")
  set(seeds_script "${CMAKE_CURRENT_SOURCE_DIR}/corpus/script" "${CMAKE_CURRENT_SOURCE_DIR}/regressions/script")
  foreach(target preset override script)
    add_test(NAME fuzz.${target}
             COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh" "${fuzz_build}/${target}_fuzzer" ${target}
                     ${SKY_FUZZ_SECONDS} "${fuzz_build}/work" ${seeds_${target}})
    set_tests_properties(fuzz.${target} PROPERTIES FIXTURES_REQUIRED sky_fuzz LABELS fuzz TIMEOUT 300)
  endforeach()
endif()
