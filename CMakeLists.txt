cmake_minimum_required(VERSION 3.25)
project(snakebot VERSION 0.1.0 LANGUAGES CXX)

# Every Python here (the module, its tests, the scripts' tests) is Debian's /usr/bin/python3 unless
# Python3_EXECUTABLE says otherwise: the first python3 on PATH may be another build, without Debian's
# NumPy, DEAP and pytest. Set before the first find_package(Python3), which caches what it finds.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)
include(cmake/sanitize.cmake)

# Every dependency is a Debian package found through CMake configs or pkg-config; nothing is vendored.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(LibXml2 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
# The second physics engine (physics.engine = "mujoco"), Debian libmujoco-dev 2.2.
find_package(mujoco REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
# NLopt (libnlopt-cxx-dev): the serpenoid baseline's optimizer, core/maximize.h. Its C++ header
# wraps the C library, so pkg-config's `nlopt` (-lnlopt) is all it links.
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)

# The layers, lowest first (README, "Layout"; cmake/layers.cmake): one library a folder of src/, each linking
# only the layers below it. A layer links PUBLIC what its headers include (its users need it too) and PRIVATE
# what only its .cpp files do. Text resources are compiled into the lowest layer that reads them
# (cmake/embed.cmake), so that the binary runs from anywhere.
include(cmake/layers.cmake)
include(cmake/embed.cmake)

snakebot_layer(core)
target_link_libraries(snakebot_core PUBLIC nlohmann_json::nlohmann_json
                      PRIVATE tomlplusplus::tomlplusplus fmt::fmt PkgConfig::NLOPT)
embed_text(core ${CMAKE_SOURCE_DIR}/configs/default.toml default_config_toml)
foreach(preset sidewinding forward tunnel head)
  embed_text(core ${CMAKE_SOURCE_DIR}/configs/presets/${preset}.toml preset_${preset}_toml)
endforeach()

snakebot_layer(sim)  # with its subfolders ode/, mujoco/ and worlds/
target_link_libraries(snakebot_sim PUBLIC snakebot_core PkgConfig::ODE mujoco::mujoco Threads::Threads
                      PRIVATE fmt::fmt)

snakebot_layer(gp)
target_link_libraries(snakebot_gp PUBLIC snakebot_core snakebot_sim TBB::tbb
                      PRIVATE LibXml2::LibXml2 fmt::fmt Threads::Threads)
embed_text(gp ${CMAKE_SOURCE_DIR}/schema/genome.xsd genome_xsd)

snakebot_layer(tasks)
target_link_libraries(snakebot_tasks PUBLIC snakebot_core snakebot_sim snakebot_gp PRIVATE fmt::fmt)

# The report pages (docs/REPORT.md): web/build.mjs bundles three.js from web/node_modules (installed by
# `npm ci --prefix web`, see README) into the page templates, which are compiled into the binary.
find_program(NODE_EXECUTABLE node REQUIRED)
foreach(package three esbuild playwright-core)
  if(NOT EXISTS ${CMAKE_SOURCE_DIR}/web/node_modules/${package}/package.json)
    message(FATAL_ERROR "web/node_modules/${package} is missing: run `npm ci --prefix web` first (README, set-up)")
  endif()
endforeach()
file(GLOB WEB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/web/src/*.html ${CMAKE_SOURCE_DIR}/web/src/*.css
     ${CMAKE_SOURCE_DIR}/web/src/replay/*.js)
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/web/replay_page.html ${CMAKE_BINARY_DIR}/web/run_page.html
         ${CMAKE_BINARY_DIR}/web/paper_page.html
  COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/web/build.mjs ${CMAKE_BINARY_DIR}/web
  DEPENDS ${WEB_SOURCES} ${CMAKE_SOURCE_DIR}/web/build.mjs ${CMAKE_SOURCE_DIR}/web/package-lock.json
  COMMENT "Building the report pages (three.js bundled by esbuild)")
snakebot_layer(report)
target_link_libraries(snakebot_report PUBLIC snakebot_core snakebot_sim snakebot_gp PRIVATE snakebot_tasks fmt::fmt)
embed_text(report ${CMAKE_BINARY_DIR}/web/replay_page.html replay_page_html)
embed_text(report ${CMAKE_BINARY_DIR}/web/run_page.html run_page_html)

snakebot_layer(experiment)
target_link_libraries(snakebot_experiment PUBLIC snakebot_core snakebot_sim snakebot_gp snakebot_tasks snakebot_report
                      PRIVATE fmt::fmt)
embed_text(experiment ${CMAKE_BINARY_DIR}/web/paper_page.html paper_page_html)

# MPI (src/cluster/, docs/CLUSTER.md: islands, and one population farmed over the ranks) is optional:
# without it everything else builds and tests, and `evolve` simply has no --islands flag. The cluster layer
# stands beside experiment, not above it: neither includes the other, and the CLI joins them.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  snakebot_layer(cluster)
  target_link_libraries(snakebot_cluster PUBLIC snakebot_core snakebot_gp
                        PRIVATE snakebot_tasks MPI::MPI_CXX fmt::fmt Threads::Threads)
  target_compile_definitions(snakebot_cluster PUBLIC SNAKEBOT_WITH_MPI)  # whoever links it may use it
endif()

# The CLI's subcommands (main.cpp is the executable's): they join experiment and, with MPI, cluster.
if(MPI_CXX_FOUND)
  snakebot_layer(cli EXCLUDE main.cpp)
  target_link_libraries(snakebot_cli PUBLIC snakebot_cluster)
else()
  snakebot_layer(cli EXCLUDE main.cpp island_options.h)  # the --islands flags are cluster's
endif()
target_link_libraries(snakebot_cli PUBLIC snakebot_core CLI11::CLI11
                      PRIVATE snakebot_gp snakebot_tasks snakebot_report snakebot_experiment fmt::fmt TBB::tbb)

# Every layer at once, for what stands outside them all and may use any: the tests and the fuzz targets.
add_library(snakebot_layers INTERFACE)
target_link_libraries(snakebot_layers INTERFACE snakebot_core snakebot_sim snakebot_gp snakebot_tasks snakebot_report
                      snakebot_experiment $<TARGET_NAME_IF_EXISTS:snakebot_cluster> snakebot_cli)

add_executable(snakebot src/cli/main.cpp)
target_link_libraries(snakebot PRIVATE snakebot_cli)

option(SNAKEBOT_TESTS "Build the tests" ON)
if(SNAKEBOT_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  # tests/MODULE/[SUB/]FILE_test.cpp tests src/MODULE/[SUB/]FILE.* (its first line says which; the ctest
  # scripts.check_test_mirror holds every src .cpp to it, tests/mirror_exempt.txt lists the glue that has none);
  # tests/cluster/ has its own binary below.
  set(TEST_SOURCES)
  foreach(module core sim gp tasks report experiment cli)
    file(GLOB_RECURSE MODULE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/${module}/*_test.cpp)
    list(APPEND TEST_SOURCES ${MODULE_TEST_SOURCES})
  endforeach()
  add_executable(snakebot_tests ${TEST_SOURCES})
  target_include_directories(snakebot_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)  # "support/..." from any subdirectory
  target_link_libraries(snakebot_tests PRIVATE snakebot_layers fmt::fmt LibXml2::LibXml2 tomlplusplus::tomlplusplus
                        GTest::gtest_main)
  target_compile_definitions(snakebot_tests PRIVATE SNAKEBOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             SNAKEBOT_BINARY="$<TARGET_FILE:snakebot>")
  add_dependencies(snakebot_tests snakebot)
  # The layers hold: from each, a header of the layer above it is not found (cmake/layers.cmake).
  set(LAYER_CHECKS core:sim sim:gp gp:tasks tasks:report report:experiment experiment:cli)
  if(MPI_CXX_FOUND)
    list(APPEND LAYER_CHECKS cluster:experiment experiment:cluster cluster:cli)
  endif()
  foreach(check ${LAYER_CHECKS})
    string(REPLACE ":" ";" pair ${check})
    snakebot_layer_check(${pair})
  endforeach()
  # And every header compiles alone with what its layer gives its users, so that one no .cpp of its own layer
  # includes holds to the layers too: the build of CMake's header-set check, as a test.
  add_test(NAME layers.headers
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target all_verify_interface_header_sets)
  set_tests_properties(layers.headers PROPERTIES TIMEOUT 1200)
  include(GoogleTest)
  gtest_discover_tests(snakebot_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  # The replay page in headless Chromium (Debian package chromium), driven by web/node_modules/playwright-core.
  add_test(NAME browser_report COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/browser/report_page.test.mjs
           $<TARGET_FILE:snakebot> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/browser_report)
  set_tests_properties(browser_report PROPERTIES TIMEOUT 600)
  # The paper page of a tiny `experiment paper` in the same browser.
  add_test(NAME browser_paper COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/browser/paper_page.test.mjs
           $<TARGET_FILE:snakebot> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/browser_paper)
  set_tests_properties(browser_paper PROPERTIES TIMEOUT 600)
  # The Python scripts of bench/ and scripts/: tests/scripts/NAME_test.py, unittest files run as programs.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  file(GLOB SCRIPT_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/scripts/*_test.py)
  foreach(test_file ${SCRIPT_TESTS})
    get_filename_component(name ${test_file} NAME_WE)
    string(REGEX REPLACE "_test$" "" name ${name})
    add_test(NAME scripts.${name} COMMAND ${Python3_EXECUTABLE} ${test_file} -v)
    set_tests_properties(scripts.${name} PROPERTIES TIMEOUT 120)
  endforeach()
  # Every fuzz target of tests/fuzz/ (docs/HARDENING.md) is also a plain program that runs its seed corpus and
  # its regression inputs once, so every build replays them; the libFuzzer build links the same file with
  # libFuzzer instead.
  file(GLOB FUZZ_TARGET_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/fuzz/*_fuzz.cpp)
  foreach(source ${FUZZ_TARGET_SOURCES})
    get_filename_component(target ${source} NAME_WE)
    string(REGEX REPLACE "_fuzz$" "" name ${target})
    if(name STREQUAL "migrant" AND NOT MPI_CXX_FOUND)
      continue()  # the island model's messages exist only in builds with MPI
    endif()
    add_executable(${target}_replay ${source} ${CMAKE_SOURCE_DIR}/tests/fuzz/support/replay_main.cpp)
    target_link_libraries(${target}_replay PRIVATE snakebot_layers)
    add_test(NAME fuzz_replay.${name} COMMAND ${target}_replay ${CMAKE_SOURCE_DIR}/tests/fuzz/corpus/${name}
                                              ${CMAKE_SOURCE_DIR}/tests/fuzz/regressions/${name})
    set_tests_properties(fuzz_replay.${name} PROPERTIES TIMEOUT 300)
    if(SNAKEBOT_FUZZ)
      add_executable(${target} ${source})
      target_link_libraries(${target} PRIVATE snakebot_layers)
      target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    endif()
  endforeach()
  if(MPI_CXX_FOUND)
    # Unit tests of src/cluster/ (one process, MPI not initialized): tests/cluster/*.cpp, not its mpi/ folder.
    file(GLOB CLUSTER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/cluster/*.cpp)
    add_executable(snakebot_cluster_tests ${CLUSTER_TEST_SOURCES})
    target_include_directories(snakebot_cluster_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)  # "support/..."
    target_link_libraries(snakebot_cluster_tests PRIVATE snakebot_cluster GTest::gtest_main)
    gtest_discover_tests(snakebot_cluster_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
    # The collective calls of src/cluster/ in one job of 2 ranks: tests/cluster/mpi/*.cpp, whose main() holds
    # MPI for the whole run; every rank runs every test, in the same order. One ctest per suite.
    file(GLOB CLUSTER_MPI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/cluster/mpi/*.cpp)
    add_executable(snakebot_cluster_mpi_tests ${CLUSTER_MPI_TEST_SOURCES})
    target_include_directories(snakebot_cluster_mpi_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
    target_link_libraries(snakebot_cluster_mpi_tests PRIVATE snakebot_cluster snakebot_tasks GTest::gtest)
    foreach(suite TrialFarmOverRanks ArchipelagoOverRanks)
      add_test(NAME cluster.mpi.${suite}
               COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe -np 2
                       $<TARGET_FILE:snakebot_cluster_mpi_tests> --gtest_filter=${suite}.*)
      set_tests_properties(cluster.mpi.${suite} PROPERTIES TIMEOUT 120 RESOURCE_LOCK mpi)
    endforeach()
    # Real `mpirun -np 2` runs of the program, checked by a script.
    foreach(case migration determinism resume corrupt single lock)
      add_test(NAME islands.mpi.${case}
               COMMAND ${CMAKE_SOURCE_DIR}/tests/cluster/islands_mpi.sh ${case} $<TARGET_FILE:snakebot>
                       ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/islands_mpi_${case})
      set_tests_properties(islands.mpi.${case} PROPERTIES TIMEOUT 120 RESOURCE_LOCK mpi)
    endforeach()
    # One population farmed over the ranks (plain `evolve` / `experiment` under mpirun): 2-3 ranks.
    foreach(case identity confirm killed flags campaign)
      add_test(NAME farm.mpi.${case}
               COMMAND ${CMAKE_SOURCE_DIR}/tests/cluster/farm_mpi.sh ${case} $<TARGET_FILE:snakebot>
                       ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/farm_mpi_${case})
      set_tests_properties(farm.mpi.${case} PROPERTIES TIMEOUT 300 RESOURCE_LOCK mpi)
    endforeach()
    set_tests_properties(farm.mpi.campaign PROPERTIES TIMEOUT 600)  # two tiny campaigns: 2.5-4 min here
  endif()
endif()

option(SNAKEBOT_BENCH "Build the benchmarks" ON)
if(SNAKEBOT_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
  if(BENCH_SOURCES)
    add_executable(snakebot_bench ${BENCH_SOURCES})
    target_link_libraries(snakebot_bench PRIVATE snakebot_tasks benchmark::benchmark_main)
    target_compile_definitions(snakebot_bench PRIVATE SNAKEBOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endif()
endif()

# The Python module `snakebot` (python/, docs/PYTHON.md) is optional, like MPI: without pybind11 (Debian
# pybind11-dev) or Python's headers everything else builds and tests. It is built for the interpreter
# chosen at the top of this file.
find_package(Python3 COMPONENTS Interpreter Development)
if(Python3_Development_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  set(Python_EXECUTABLE ${Python3_EXECUTABLE})
  find_package(pybind11 CONFIG)
endif()
if(SNAKEBOT_SANITIZER_FLAGS OR SNAKEBOT_FUZZ)
  # A sanitized extension cannot be loaded into the unsanitized interpreter: those builds leave it out.
  message(STATUS "sanitized build: the Python module is not built")
elseif(pybind11_FOUND)
  add_subdirectory(python)
else()
  message(STATUS "pybind11 or Python's headers not found: the Python module is not built")
endif()
