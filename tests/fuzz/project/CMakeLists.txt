# The fuzz targets, a project of its own so that they build with clang's libFuzzer while the main
# build uses g++ (tests/fuzz/CMakeLists.txt configures it from a ctest fixture):
#   cmake -S tests/fuzz/project -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ && cmake --build build/fuzz
# Each target links the sources it exercises, built with -fsanitize=fuzzer,address,undefined.
cmake_minimum_required(VERSION 3.20)
project(skyeditor_fuzz CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
get_filename_component(SKY_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../../.." ABSOLUTE)
find_package(nlohmann_json REQUIRED)
find_package(glm REQUIRED)

set(SKY_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -O1)
# The code under test, once, as a static library with the sanitizers but without the fuzzer's main.
add_library(sky_fuzz_code STATIC
  ${SKY_ROOT}/presets/atomic_file.cpp
  ${SKY_ROOT}/presets/diagnostic.cpp
  ${SKY_ROOT}/presets/file_reader.cpp
  ${SKY_ROOT}/presets/json_reader.cpp
  ${SKY_ROOT}/presets/overrides.cpp
  ${SKY_ROOT}/presets/preset.cpp
  ${SKY_ROOT}/renderer/core/atmosphere.cpp
  ${SKY_ROOT}/renderer/core/scene_fields.cpp
  ${SKY_ROOT}/renderer/core/sun_arc.cpp
  ${SKY_ROOT}/app/io/sweep.cpp
  ${SKY_ROOT}/ui/document.cpp
  ${SKY_ROOT}/ui/field_names.cpp
  ${SKY_ROOT}/ui/undo_label.cpp
  ${SKY_ROOT}/app/editor/editor_script.cpp
)
target_include_directories(sky_fuzz_code PUBLIC "${SKY_ROOT}")
target_link_libraries(sky_fuzz_code PUBLIC nlohmann_json::nlohmann_json glm::glm)
target_compile_options(sky_fuzz_code PUBLIC -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                                            -fno-omit-frame-pointer -O1)

foreach(target preset override script)
  add_executable(${target}_fuzzer ${target}_fuzzer.cpp)
  target_link_libraries(${target}_fuzzer PRIVATE sky_fuzz_code)
  target_compile_options(${target}_fuzzer PRIVATE ${SKY_FUZZ_FLAGS})
  target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
