# skyeditor — the executable: command-line subcommands now; the GLFW editor loop comes later.
add_executable(skyeditor
  cli.cpp
  main.cpp
  presets_command.cpp
  validate_command.cpp
)
target_include_directories(skyeditor PRIVATE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(skyeditor PRIVATE SKY_VERSION="${PROJECT_VERSION}")
target_link_libraries(skyeditor PRIVATE sky::presets CLI11::CLI11)
# run.sh runs build/skyeditor: keep the binary at the top of the build tree.
set_target_properties(skyeditor PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
