# embed_text(FILE NAME): makes `extern const char* const NAME;` available from the header
# "embedded/NAME.h", holding the file's text. Re-runs when the file changes.
function(embed_text file name)
  set(out_dir ${CMAKE_BINARY_DIR}/embedded)
  set(cpp ${out_dir}/${name}.cpp)
  add_custom_command(
    OUTPUT ${cpp} ${out_dir}/${name}.h
    COMMAND ${CMAKE_COMMAND} -DIN=${file} -DOUT_DIR=${out_dir} -DNAME=${name} -P ${CMAKE_SOURCE_DIR}/cmake/embed_run.cmake
    DEPENDS ${file} ${CMAKE_SOURCE_DIR}/cmake/embed_run.cmake
    COMMENT "Embedding ${file}")
  set(EMBEDDED_SOURCES ${EMBEDDED_SOURCES} ${cpp} PARENT_SCOPE)
endfunction()
