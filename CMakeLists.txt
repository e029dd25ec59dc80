# skyeditor: a physically based sky editor. Layers and their allowed dependencies: shared/design/architecture.md.
cmake_minimum_required(VERSION 3.25)
project(skyeditor VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SKY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SKY_WERROR "Treat warnings as errors" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(SKY_WERROR)
  add_compile_options(-Werror)
endif()
if(SKY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/Embed.cmake)

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's libimgui.a holds the core, imgui_stdlib and the GLFW and OpenGL 3 backends.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_subdirectory(renderer/core)
add_subdirectory(renderer/gl)
add_subdirectory(renderer)
add_subdirectory(presets)
add_subdirectory(ui)
add_subdirectory(app)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
  add_subdirectory(benchmarks)
endif()
