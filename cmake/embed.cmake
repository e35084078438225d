# embed_text(LAYER FILE NAME): compiles the text of FILE into the library snakebot_LAYER, as
# `extern const char* const NAME;` declared by the header "NAME.h" in the layer's include root
# (cmake/layers.cmake), so that the layer and those above it can include it. Re-runs when the file changes.
function(embed_text layer file name)
  set(header_dir ${CMAKE_BINARY_DIR}/layers/${layer})
  set(cpp ${CMAKE_BINARY_DIR}/embedded/${layer}/${name}.cpp)
  add_custom_command(
    OUTPUT ${cpp} ${header_dir}/${name}.h
    COMMAND ${CMAKE_COMMAND} -DIN=${file} -DHEADER_DIR=${header_dir} -DCPP=${cpp} -DNAME=${name} -P
            ${CMAKE_SOURCE_DIR}/cmake/embed_run.cmake
    DEPENDS ${file} ${CMAKE_SOURCE_DIR}/cmake/embed_run.cmake
    COMMENT "Embedding ${file}")
  target_sources(snakebot_${layer} PRIVATE ${cpp})
endfunction()
