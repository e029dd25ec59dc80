# Test support shared by the render tests: golden-image comparison with an update mode.
add_library(sky_test_support STATIC golden_image.cpp)
target_include_directories(sky_test_support PUBLIC "${PROJECT_SOURCE_DIR}")
# The statistics are the application's own (app/analysis/image_compare.h), so there is one comparison.
target_link_libraries(sky_test_support PUBLIC sky::analysis)
# stb is header-only; its implementation here is compiled without the project's warnings as errors.
set_source_files_properties(golden_image.cpp PROPERTIES COMPILE_OPTIONS "-Wno-missing-field-initializers;-Wno-unused-function")

sky_add_gtest(support_tests core golden_image_test.cpp)
target_link_libraries(support_tests PRIVATE sky_test_support)
