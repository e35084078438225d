# Script mode: writes OUT_DIR/NAME.{h,cpp} with the text of IN as a raw string literal.
file(READ ${IN} content)
file(MAKE_DIRECTORY ${OUT_DIR})
file(WRITE ${OUT_DIR}/${NAME}.h "#pragma once\nnamespace snakebot::embedded { extern const char* const ${NAME}; }\n")
file(WRITE ${OUT_DIR}/${NAME}.cpp
  "#include \"${NAME}.h\"\nnamespace snakebot::embedded {\nconst char* const ${NAME} = R\"SNAKEBOT_EMBED(${content})SNAKEBOT_EMBED\";\n}\n")
