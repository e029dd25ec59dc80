# sky::presets — preset JSON <-> scene state, validation, built-in presets, atomic save.
# core + nlohmann-json only (nlohmann stays out of the public headers).
file(GLOB SKY_BUILTIN_PRESETS CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/resources/presets/*.json")
sky_embed_files(
  TARGET sky_presets_builtin
  NAMESPACE sky::presets::embedded
  FUNCTION BuiltinPresetFiles
  BASE "${PROJECT_SOURCE_DIR}/resources/presets"
  FILES ${SKY_BUILTIN_PRESETS})

add_library(sky_presets
  atomic_file.cpp
  builtin_presets.cpp
  diagnostic.cpp
  file_reader.cpp
  json_reader.cpp
  overrides.cpp
  preset.cpp
  $<TARGET_OBJECTS:sky_presets_builtin>
)
add_library(sky::presets ALIAS sky_presets)
target_include_directories(sky_presets PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(sky_presets PUBLIC sky::core PRIVATE nlohmann_json::nlohmann_json)
