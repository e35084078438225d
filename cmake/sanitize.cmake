# Sanitized and fuzzing builds (docs/HARDENING.md). Both live in build directories of their own, made by
# scripts/test.sh --sanitize and scripts/fuzz.sh; the default build sets neither.
#
#   SNAKEBOT_SANITIZE  "" (default), "address" (AddressSanitizer + UndefinedBehaviorSanitizer) or "thread".
#   SNAKEBOT_FUZZ      ON: every object is compiled with libFuzzer's coverage (fuzzer-no-link) and the fuzz
#                      targets of tests/fuzz/ are linked with libFuzzer itself. Needs clang.
set(SNAKEBOT_SANITIZE "" CACHE STRING "Sanitizers: \"\", \"address\" (ASan + UBSan) or \"thread\" (TSan)")
set_property(CACHE SNAKEBOT_SANITIZE PROPERTY STRINGS "" address thread)
option(SNAKEBOT_FUZZ "Build the libFuzzer targets of tests/fuzz/ (clang)" OFF)

if(SNAKEBOT_SANITIZE STREQUAL "address")
  # Undefined behaviour stops the program (-fno-sanitize-recover), so that a test or a fuzz input fails.
  set(SNAKEBOT_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined)
elseif(SNAKEBOT_SANITIZE STREQUAL "thread")
  set(SNAKEBOT_SANITIZER_FLAGS -fsanitize=thread)
elseif(NOT SNAKEBOT_SANITIZE STREQUAL "")
  message(FATAL_ERROR "SNAKEBOT_SANITIZE must be \"\", \"address\" or \"thread\", not \"${SNAKEBOT_SANITIZE}\"")
endif()
if(SNAKEBOT_SANITIZER_FLAGS)
  # -O1 and line tables only (enough for the sanitizers' stack traces): the sanitized build compiles in
  # about half the time of the default one, and the trials spend their time in ODE, which is not rebuilt.
  add_compile_options(${SNAKEBOT_SANITIZER_FLAGS} -fno-omit-frame-pointer -O1 $<$<CXX_COMPILER_ID:Clang>:-gline-tables-only>)
  add_link_options(${SNAKEBOT_SANITIZER_FLAGS})
endif()

if(SNAKEBOT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SNAKEBOT_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  if(NOT SNAKEBOT_SANITIZE STREQUAL "address")
    message(FATAL_ERROR "SNAKEBOT_FUZZ needs SNAKEBOT_SANITIZE=address: a fuzz input must fail on memory errors")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
