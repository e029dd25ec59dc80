# Preset layer tests (ctest -L presets): format rules, round trips, the malformed corpus, atomic saves.
sky_add_gtest(presets_tests presets
  atomic_file_fault_test.cpp
  atomic_file_test.cpp
  builtin_presets_test.cpp
  corpus_test.cpp
  file_reader_test.cpp
  hardening_test.cpp
  migration_test.cpp
  overrides_test.cpp
  preset_fields_test.cpp
  preset_test.cpp
)
target_link_libraries(presets_tests PRIVATE sky::presets)
target_compile_definitions(presets_tests PRIVATE SKY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
