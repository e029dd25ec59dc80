# The application in libraries by role, so tests/app covers them and the executable only links them.
# Dependencies point one way (tests/layering/check_layers.sh checks the includes):
#   sky::sweep                      -> presets (pure: a sweep's values and frame names)
#   sky::analysis, sky::io          -> core, renderer (and presets' atomic writes, sweep, for io)
#   sky::editor_script, sky::editor -> analysis, io, ui, presets, renderer (the editor: the only GLFW)
#   sky::cli                        -> editor, analysis, io, presets, renderer (CLI11)
#   skyeditor                       -> cli
# app/command.h (exit codes, output streams) is shared by the editor and the commands; it is header-only.
find_package(tinyexr REQUIRED)

# sky::analysis — measuring: report statistics, error vs time, frame timing, stability suite, image diff, plot
add_library(sky_analysis
  analysis/accuracy.cpp
  analysis/frame_timing.cpp
  analysis/image_compare.cpp
  analysis/plot.cpp
  analysis/report.cpp
  analysis/stability_suite.cpp
)
add_library(sky::analysis ALIAS sky_analysis)
target_include_directories(sky_analysis PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(sky_analysis PUBLIC sky::renderer glm::glm)

# sky::io — what leaves as files: image encoders, render and cube-map captures, SH and Unreal Engine exports.
add_library(sky_io
  io/capture.cpp
  io/cube_capture.cpp
  io/cube_map.cpp
  io/image_io.cpp
  io/sh_export.cpp
  io/spherical_harmonics.cpp
  io/sweep_render.cpp
  io/unreal_export.cpp
)
add_library(sky::io ALIAS sky_io)
target_include_directories(sky_io PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(sky_io PUBLIC sky::renderer sky::sweep glm::glm PRIVATE sky::presets tinyexr::tinyexr)

# sky::sweep — sequences: a sweep of one preset field and its frame names (pure: no GL, no files), shared by
# the editor's script checks, the editor and `render --sweep`.
add_library(sky_sweep io/sweep.cpp)
add_library(sky::sweep ALIAS sky_sweep)
target_include_directories(sky_sweep PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(sky_sweep PUBLIC sky::presets)

# sky::editor_script — the editor's parts without a window (tests, fuzz targets): the script parser, the settings
# store, the document and its files (the unsaved-changes question, Save As, recent files), the clipboard, thumbnails.
add_library(sky_editor_script editor/editor_script.cpp editor/config_store.cpp editor/document_files.cpp
                              editor/section_clipboard.cpp
                              editor/thumbnail_cache.cpp)
add_library(sky::editor_script ALIAS sky_editor_script)
target_include_directories(sky_editor_script PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(sky_editor_script PUBLIC sky::presets sky::ui sky::sweep PRIVATE nlohmann_json::nlohmann_json)

# sky::editor — the interactive editor: the window and ImGui (editor_window), the viewport (viewport), the
# Accuracy panel's run (accuracy_run), the main loop, input, captures and exports (editor).
add_library(sky_editor editor/accuracy_run.cpp editor/editor.cpp editor/editor_window.cpp editor/pipeline_export.cpp
                       editor/viewport.cpp)
add_library(sky::editor ALIAS sky_editor)
target_include_directories(sky_editor PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(sky_editor PUBLIC sky::renderer
                                 PRIVATE sky::editor_script sky::analysis sky::io sky::presets sky::ui glfw)

# sky::cli — the command line: global options, the subcommands (one file each), their shared scene options.
add_library(sky_cli
  cli/bench_command.cpp
  cli/cli.cpp
  cli/export_command.cpp
  cli/export_sh_command.cpp
  cli/presets_command.cpp
  cli/render_command.cpp
  cli/report_command.cpp
  cli/scene_options.cpp
  cli/sweep_command.cpp
  cli/test_command.cpp
  cli/validate_command.cpp
)
add_library(sky::cli ALIAS sky_cli)
target_include_directories(sky_cli PUBLIC "${PROJECT_SOURCE_DIR}")
target_compile_definitions(sky_cli PRIVATE SKY_VERSION="${PROJECT_VERSION}")
target_link_libraries(sky_cli PUBLIC sky::renderer CLI11::CLI11
                              PRIVATE sky::editor sky::analysis sky::io sky::sweep sky::presets
                                      nlohmann_json::nlohmann_json)

# skyeditor — the executable: the editor (no subcommand) or a subcommand, through sky::cli.
add_executable(skyeditor main.cpp)
target_link_libraries(skyeditor PRIVATE sky::cli)
# run.sh runs build/skyeditor: keep the binary at the top of the build tree.
set_target_properties(skyeditor PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
