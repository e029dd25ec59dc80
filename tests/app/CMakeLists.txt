# App-layer tests (ctest -L app), GL-free, one file per part of app/'s libraries: analysis (the report's
# statistics, the accuracy measurement's probes and sweeps, frame timing's medians, the stability suite, the
# render-test comparison, the plot renderer, which writes plot_example.png into this build folder for a person
# to look at), io (the image encoders, decoded back; cube-map faces, spherical harmonics, the Unreal export),
# cli (the scene options and preset loading of the rendering commands) and the editor's script and settings.
sky_add_gtest(app_tests app
  accuracy_test.cpp
  config_store_test.cpp
  cube_map_test.cpp
  document_files_test.cpp
  editor_script_test.cpp
  frame_timing_test.cpp
  image_compare_test.cpp
  image_io_test.cpp
  plot_test.cpp
  report_test.cpp
  scene_options_test.cpp
  section_clipboard_test.cpp
  spherical_harmonics_test.cpp
  stability_suite_test.cpp
  sweep_test.cpp
  thumbnail_cache_test.cpp
  stb_image_impl.cpp
  unreal_export_test.cpp
)
find_package(tinyexr REQUIRED)
target_link_libraries(app_tests PRIVATE sky::analysis sky::io sky::cli sky::editor_script sky::sweep sky::renderer sky::presets
                                        nlohmann_json::nlohmann_json tinyexr::tinyexr)
target_compile_definitions(app_tests PRIVATE SKY_PLOT_EXAMPLE_PATH="${CMAKE_CURRENT_BINARY_DIR}/plot_example.png")
