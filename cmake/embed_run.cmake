# Script mode: writes HEADER_DIR/NAME.h and CPP with the text of IN as a raw string literal.
file(READ ${IN} content)
file(MAKE_DIRECTORY ${HEADER_DIR})
file(WRITE ${HEADER_DIR}/${NAME}.h "#pragma once\nnamespace snakebot::embedded { extern const char* const ${NAME}; }\n")
file(WRITE ${CPP}
  "#include \"${NAME}.h\"\nnamespace snakebot::embedded {\nconst char* const ${NAME} = R\"SNAKEBOT_EMBED(${content})SNAKEBOT_EMBED\";\n}\n")
