# Image encoders (PNG, HDR, EXR into memory), a library so the tests and later the editor use them.
find_package(tinyexr REQUIRED)
add_library(sky_image_io image_io.cpp)
target_include_directories(sky_image_io PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(sky_image_io PRIVATE tinyexr::tinyexr)

# The report's statistics and tables (pure), a library so tests/app can test them.
add_library(sky_report report.cpp)
target_include_directories(sky_report PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(sky_report PUBLIC glm::glm)

# A CPU plot renderer (RGBA8, no GL) for reports such as error against time.
add_library(sky_plot plot.cpp)
target_include_directories(sky_plot PUBLIC "${PROJECT_SOURCE_DIR}")

# Sequences: sweeps of one field and their frame names (pure), a library so tests/app test them.
add_library(sky_sweep sweep.cpp)
target_include_directories(sky_sweep PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(sky_sweep PUBLIC sky::presets)

# The editor's script parser and settings store (no window, no GL), a library so tests/app and the
# fuzz targets reach them.
add_library(sky_editor_script editor/editor_script.cpp editor/config_store.cpp)
target_include_directories(sky_editor_script PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(sky_editor_script PUBLIC sky::presets sky::ui sky_sweep PRIVATE nlohmann_json::nlohmann_json)

# What pipelines outside the editor use, pure (no GL, no files): the render-test image comparison, cube-map
# faces, spherical-harmonic irradiance and the Unreal Engine export. A library so tests/app and the golden
# tests (tests/support) use the same code as the commands.
add_library(sky_pipeline cube_map.cpp image_compare.cpp spherical_harmonics.cpp unreal_export.cpp)
target_include_directories(sky_pipeline PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(sky_pipeline PUBLIC sky::core glm::glm)

# skyeditor — the executable: the GLFW editor (no subcommand) and the command-line subcommands.
add_executable(skyeditor
  accuracy.cpp
  bench_command.cpp
  capture.cpp
  cli.cpp
  cube_capture.cpp
  editor/editor.cpp
  editor/pipeline_export.cpp
  export_command.cpp
  export_sh_command.cpp
  frame_timing.cpp
  main.cpp
  presets_command.cpp
  render_command.cpp
  report_command.cpp
  scene_options.cpp
  sh_export.cpp
  stability_suite.cpp
  sweep_command.cpp
  sweep_render.cpp
  test_command.cpp
  validate_command.cpp
)
target_include_directories(skyeditor PRIVATE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(skyeditor PRIVATE SKY_VERSION="${PROJECT_VERSION}")
target_link_libraries(skyeditor PRIVATE sky_editor_script sky_sweep sky::presets sky::renderer sky::ui sky_image_io sky_pipeline sky_report sky_plot CLI11::CLI11
                                        nlohmann_json::nlohmann_json glfw)
# run.sh runs build/skyeditor: keep the binary at the top of the build tree.
set_target_properties(skyeditor PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
