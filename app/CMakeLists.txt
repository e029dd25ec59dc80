# Image encoders (PNG, HDR, EXR into memory), a library so the tests and later the editor use them.
find_package(tinyexr REQUIRED)
add_library(sky_image_io image_io.cpp)
target_include_directories(sky_image_io PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(sky_image_io PRIVATE tinyexr::tinyexr)

# skyeditor — the executable: the GLFW editor (no subcommand) and the command-line subcommands.
add_executable(skyeditor
  bench_command.cpp
  capture.cpp
  cli.cpp
  editor/config_store.cpp
  editor/editor.cpp
  editor/editor_script.cpp
  main.cpp
  presets_command.cpp
  render_command.cpp
  scene_options.cpp
  validate_command.cpp
)
target_include_directories(skyeditor PRIVATE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(skyeditor PRIVATE SKY_VERSION="${PROJECT_VERSION}")
target_link_libraries(skyeditor PRIVATE sky::presets sky::renderer sky::ui sky_image_io CLI11::CLI11
                                        nlohmann_json::nlohmann_json glfw)
# run.sh runs build/skyeditor: keep the binary at the top of the build tree.
set_target_properties(skyeditor PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
