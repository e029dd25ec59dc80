# App-layer tests (ctest -L app): the image encoders, decoded back; the report's statistics.
sky_add_gtest(app_tests app
  image_io_test.cpp
  report_test.cpp
  stb_image_impl.cpp
)
find_package(tinyexr REQUIRED)
target_link_libraries(app_tests PRIVATE sky_image_io sky_report tinyexr::tinyexr)
