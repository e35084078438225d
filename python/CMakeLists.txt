# The Python module `snakebot` (docs/PYTHON.md): the extension _snakebot (bindings of the layers the CLI
# links, as they are) and the pure-Python package around it, both put in build/python/snakebot/ so that
# `PYTHONPATH=build/python` imports it from the build tree.
set(PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/snakebot)

file(GLOB BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_snakebot ${BINDING_SOURCES})
# The layers its bindings include (the lower ones come with them) and what they include themselves.
target_link_libraries(_snakebot PRIVATE snakebot_tasks snakebot_report fmt::fmt)
set_target_properties(_snakebot PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PYTHON_PACKAGE_DIR})

# The package's .py files, copied next to the extension whenever they change.
file(GLOB PACKAGE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/snakebot/*.py)
set(PACKAGE_COPIES)
foreach(file ${PACKAGE_FILES})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${PYTHON_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${file})
  list(APPEND PACKAGE_COPIES ${PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(python_package ALL DEPENDS ${PACKAGE_COPIES})
add_dependencies(_snakebot python_package)

# tests/python/ (pytest), run by CTest against the module in the build tree, with the CLI it is compared to.
if(SNAKEBOT_TESTS)
  add_test(NAME python COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python)
  # Run alone: two of its tests time one thread against two, which other tests on the cores would blur.
  set_tests_properties(python PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SNAKEBOT_BINARY=$<TARGET_FILE:snakebot>;SNAKEBOT_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endif()
