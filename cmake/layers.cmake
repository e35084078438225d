# The layers of src/ (README, "Layout"): one static library a folder, each linking only the layers below it.
#
# Every header is included by its path from src/ ("gp/genome.h"), but no library is given src/ itself as an
# include directory: that would let any file include any other. Each library gets an include root of its own,
# build/layers/NAME/, holding one link, NAME -> src/NAME (and the layer's embedded texts, cmake/embed.cmake). A
# library therefore sees its own headers and those of the libraries it links, and no others: an #include of a
# layer it does not link fails to compile ("tasks/task.h: No such file or directory"), and linking upwards to
# make it compile is a change to this file's callers that a reviewer sees.

# snakebot_layer(NAME [EXCLUDE FILE...]): the library snakebot_NAME of every .cpp under src/NAME/ (subfolders
# included) but the EXCLUDE ones, with its include root. Its headers (but the EXCLUDE ones) are its header set,
# each of which `make all_verify_interface_header_sets` (the test layers.headers) compiles alone with what the
# layer gives its users: so a header that no .cpp of its own layer includes cannot include upwards either.
# Position-independent, so that the Python module (a shared object, python/) links the same libraries as the
# CLI; every build compiles them so, with or without the module, so that both run the same objects.
function(snakebot_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "EXCLUDE")
  set(dir ${CMAKE_SOURCE_DIR}/src/${name})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  file(GLOB_RECURSE headers CONFIGURE_DEPENDS ${dir}/*.h)
  foreach(excluded ${arg_EXCLUDE})
    list(REMOVE_ITEM sources ${dir}/${excluded})
    list(REMOVE_ITEM headers ${dir}/${excluded})
  endforeach()
  set(root ${CMAKE_BINARY_DIR}/layers/${name})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${dir} ${root}/${name} SYMBOLIC)
  # The headers as the include root shows them (root/NAME/... through the link), which makes root the
  # library's include directory.
  list(TRANSFORM headers REPLACE "^${dir}/" "${root}/${name}/")
  add_library(snakebot_${name} STATIC ${sources})
  target_sources(snakebot_${name} PUBLIC FILE_SET HEADERS BASE_DIRS ${root} FILES ${headers})
  set_target_properties(snakebot_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON VERIFY_INTERFACE_HEADER_SETS ON)
endfunction()

# snakebot_layer_check(LAYER ABOVE): the test layers.LAYER_sees_no_ABOVE, which compiles a file of LAYER's
# include directories that includes core/error.h (found: the directories are right), then the first header of
# src/ABOVE/, and passes only when the compiler says that header does not exist.
function(snakebot_layer_check layer above)
  file(GLOB above_headers RELATIVE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/src/${above}/*.h)
  list(SORT above_headers)
  list(GET above_headers 0 header)
  set(probe ${CMAKE_BINARY_DIR}/layers/checks/${layer}_includes_${above}.cpp)
  file(CONFIGURE OUTPUT ${probe} CONTENT "#include \"core/error.h\"\n#include \"${header}\"\n")
  # The layer roots among its include directories (its own and every linked layer's), in a response file.
  set(roots "$<FILTER:$<TARGET_PROPERTY:snakebot_${layer},INCLUDE_DIRECTORIES>,INCLUDE,^${CMAKE_BINARY_DIR}/layers/>")
  file(GENERATE OUTPUT ${probe}.flags CONTENT "-I$<JOIN:${roots},\n-I>\n")
  add_test(NAME layers.${layer}_sees_no_${above}
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only @${probe}.flags ${probe})
  # gcc says "X: No such file or directory", clang "'X' file not found": either is the layer's wall.
  set_tests_properties(layers.${layer}_sees_no_${above} PROPERTIES
                       PASS_REGULAR_EXPRESSION "${header}: No such file or directory;'${header}' file not found"
                       TIMEOUT 60)
endfunction()
