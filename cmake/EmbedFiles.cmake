# prisme_embed_files(OUTPUT <cpp> NAMESPACE <ns> FILES <file>...)
# Generates a C++ source that defines <ns>::files(): the name (file name without
# directory) and the exact text of every listed file. Regenerated when a file changes.
function(prisme_embed_files)
  cmake_parse_arguments(ARG "" "OUTPUT;NAMESPACE" "FILES" ${ARGN})
  string(REPLACE ";" "|" files_arg "${ARG_FILES}")
  add_custom_command(
    OUTPUT ${ARG_OUTPUT}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${ARG_OUTPUT} -DNAMESPACE=${ARG_NAMESPACE}
            "-DFILES=${files_arg}" -P ${CMAKE_SOURCE_DIR}/cmake/embed_script.cmake
    DEPENDS ${ARG_FILES} ${CMAKE_SOURCE_DIR}/cmake/embed_script.cmake
    COMMENT "Embedding ${ARG_OUTPUT}"
    VERBATIM)
endfunction()
