# App-layer tests (ctest -L app): the image encoders, decoded back; the render-test comparison, cube-map
# faces, spherical harmonics, the Unreal export; the report's statistics; the plot
# renderer, which writes plot_example.png into this build folder for a person to look at.
sky_add_gtest(app_tests app
  config_store_test.cpp
  editor_script_test.cpp
  cube_map_test.cpp
  image_compare_test.cpp
  image_io_test.cpp
  spherical_harmonics_test.cpp
  unreal_export_test.cpp
  ${PROJECT_SOURCE_DIR}/app/sh_export.cpp
  plot_test.cpp
  report_test.cpp
  sweep_test.cpp
  stb_image_impl.cpp
)
find_package(tinyexr REQUIRED)
target_link_libraries(app_tests PRIVATE sky_editor_script sky_sweep sky_image_io sky_pipeline sky_plot sky_report sky::renderer sky::presets nlohmann_json::nlohmann_json tinyexr::tinyexr)
target_compile_definitions(app_tests PRIVATE SKY_PLOT_EXAMPLE_PATH="${CMAKE_CURRENT_BINARY_DIR}/plot_example.png")
