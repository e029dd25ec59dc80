# sky_embed_files(TARGET name NAMESPACE ns FUNCTION fn BASE dir FILES f...): an object library
# whose generated source holds each file's bytes, reachable as ns::fn() -> span of {path, text}.
set(SKY_EMBED_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/EmbedFiles.cmake")

function(sky_embed_files)
  cmake_parse_arguments(ARG "" "TARGET;NAMESPACE;FUNCTION;BASE" "FILES" ${ARGN})
  set(out "${CMAKE_CURRENT_BINARY_DIR}/${ARG_TARGET}.cpp")
  add_custom_command(
    OUTPUT "${out}"
    COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${out}" "-DNAMESPACE=${ARG_NAMESPACE}" "-DFUNCTION=${ARG_FUNCTION}"
            "-DBASE=${ARG_BASE}" "-DFILES=${ARG_FILES}" -P "${SKY_EMBED_SCRIPT}"
    DEPENDS ${ARG_FILES} "${SKY_EMBED_SCRIPT}"
    COMMENT "Embedding ${ARG_TARGET}"
    VERBATIM)
  add_library(${ARG_TARGET} OBJECT "${out}")
  target_include_directories(${ARG_TARGET} PUBLIC "${PROJECT_SOURCE_DIR}")
endfunction()
