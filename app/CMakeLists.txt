# skyeditor — the executable: command-line subcommands now; the GLFW editor loop comes later.
add_executable(skyeditor
  cli.cpp
  image_io.cpp
  main.cpp
  presets_command.cpp
  render_command.cpp
  validate_command.cpp
)
target_include_directories(skyeditor PRIVATE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(skyeditor PRIVATE SKY_VERSION="${PROJECT_VERSION}")
find_package(tinyexr REQUIRED)
target_link_libraries(skyeditor PRIVATE sky::presets sky::renderer CLI11::CLI11 tinyexr::tinyexr)
# run.sh runs build/skyeditor: keep the binary at the top of the build tree.
set_target_properties(skyeditor PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
