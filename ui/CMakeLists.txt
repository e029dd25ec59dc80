# sky::ui — the editor's panels and their pure logic (core + imgui; no GL calls, no file I/O).
add_library(sky_ui
  accuracy_panel.cpp
  camera_control.cpp
  camera_input.cpp
  coefficient_color.cpp
  document.cpp
  editor_panels.cpp
  exposure_panel.cpp
  field_edit.cpp
  field_names.cpp
  file_names.cpp
  frame_pacing.cpp
  inspector.cpp
  preset_browser.cpp
  sequence_panel.cpp
  snapshots.cpp
  undo_label.cpp
  viewport_layout.cpp
)
add_library(sky::ui ALIAS sky_ui)
target_include_directories(sky_ui PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(sky_ui PUBLIC sky::core PkgConfig::IMGUI)
