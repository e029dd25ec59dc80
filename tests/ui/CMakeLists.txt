sky_add_gtest(ui_tests ui
  accuracy_panel_test.cpp
  camera_control_test.cpp
  camera_input_test.cpp
  coefficient_color_test.cpp
  document_test.cpp
  field_edit_test.cpp
  file_names_test.cpp
  frame_pacing_test.cpp
  inspector_test.cpp
  snapshots_test.cpp
  undo_label_test.cpp
  undo_stack_test.cpp
  viewport_layout_test.cpp
)
target_link_libraries(ui_tests PRIVATE sky::ui sky::presets)
