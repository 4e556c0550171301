cmake_minimum_required(VERSION 3.25)
project(moorsim VERSION 0.1.0 DESCRIPTION "Mooring-line analysis: quasi-static and lumped-mass dynamics"
        LANGUAGES CXX)

option(MOORSIM_BUILD_TESTS "Build the test suite" ON)
option(MOORSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(MOORSIM_BUILD_APPS "Build the moorsim command-line tool" ON)
option(MOORSIM_WERROR "Treat compiler warnings as errors" OFF)
option(MOORSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MOORSIM_BUILD_PYTHON "Build the Python package (pybind11 extension moorsim._moorsim)" ON)
option(MOORSIM_LONG_VALIDATION "Build the long validation programs (time-domain runs of the reference cases; scripts/test leaves them out of its sanitizer build)" ON)
option(MOORSIM_TEST_GROUPS "Link the test sources of each group (unit, validation, long_validation, c_api) into one program per group" ON)
option(MOORSIM_TEST_PCH "Compile the test programs with one shared precompiled header (tests/support/pch.hpp)" ON)
option(MOORSIM_BUILD_FUZZ "Build the libFuzzer targets of fuzz/ (Clang only; instruments the whole build)" OFF)
option(MOORSIM_UNITY_BUILD "Compile each library, the tool and the Python extension as a few unity sources (about 40% less compile time; an edit recompiles its whole batch)" ON)
option(MOORSIM_FUZZ_EDGES_ONLY "With MOORSIM_BUILD_FUZZ: coverage by edge counters only, no comparison tracing (faster tests in the same build, weaker fuzzing)" OFF)
set(MOORSIM_PYTHON "/usr/bin/python3" CACHE FILEPATH
    "Python interpreter for the Python and CLI tests (Debian's, which sees the apt packages)")

option(MOORSIM_CCACHE "Compile through ccache when it is installed (its cache in the user's cache directory, shared by every clone)" ON)
if(MOORSIM_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(MOORSIM_CCACHE_PROGRAM ccache)
  if(MOORSIM_CCACHE_PROGRAM)
    # base_dir: paths below the clone's parent folder are hashed relative to the build folder, so that clones at
    # other paths (CI's fresh clone, git worktrees) hit the same cache entries. The sloppiness lets the test
    # programs' precompiled header be cached (pch_defines, time_macros) and reused (include_file_mtime/ctime).
    # NOHASHDIR: builds with line tables (the sanitizer build) hash no working folder either. PCH_EXTSUM: a test
    # object hashes the sum of what its precompiled header is made of (cmake/pch-sum.cmake), not the header, which
    # records absolute paths. cmake/ccache-launch.sh makes the absolute paths that CMake passes through -Xclang
    # (Clang's precompiled header) relative, which base_dir does not.
    get_filename_component(_moorsim_ccache_base "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
    set(_moorsim_launcher ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${_moorsim_ccache_base}
        CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime CCACHE_NOHASHDIR=1
        CCACHE_PCH_EXTSUM=1 ${CMAKE_CURRENT_SOURCE_DIR}/cmake/ccache-launch.sh ${MOORSIM_CCACHE_PROGRAM})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${_moorsim_launcher})
    # The test programs' precompiled header goes through ccache's depend mode (tests/support/CMakeLists.txt).
    set(MOORSIM_CCACHE_DEPEND_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_DEPEND=1 ${_moorsim_launcher})
    set(CMAKE_C_COMPILER_LAUNCHER ${_moorsim_launcher})
  endif()
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(MoorsimTargets)
include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)

# Where the validation data of ../shared lives (read in place by the validation tests).
set(MOORSIM_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH "The shared reference folder")

if(MOORSIM_BUILD_TESTS)
  enable_testing()
  # The order of a parallel ctest: it starts the tests in decreasing order of their cost, the average time of their
  # earlier runs in Testing/Temporary/CTestCostData.txt. A fresh build has no such file, and its tests would start in
  # the order they were added, the long validation programs last, so that -j2 ended on one long test alone. A fresh
  # build folder therefore starts from the costs measured in cmake/ctest-costs-*.txt (the sanitizer build's own, as
  # its tests take 3-10 times their Release time and in another order); ctest replaces them by its own after each
  # run. To refresh a seed: copy a build's CTestCostData.txt over it after a run of the whole suite.
  set(_moorsim_cost_file "${CMAKE_BINARY_DIR}/Testing/Temporary/CTestCostData.txt")
  if(MOORSIM_SANITIZE)
    set(_moorsim_cost_seed "${CMAKE_CURRENT_SOURCE_DIR}/cmake/ctest-costs-sanitize.txt")
  else()
    set(_moorsim_cost_seed "${CMAKE_CURRENT_SOURCE_DIR}/cmake/ctest-costs-release.txt")
  endif()
  if(NOT EXISTS "${_moorsim_cost_file}" AND EXISTS "${_moorsim_cost_seed}")
    file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary")
    file(COPY_FILE "${_moorsim_cost_seed}" "${_moorsim_cost_file}")
  endif()
  # The C++ test programs' temporary folder (moorsim_add_test_program).
  set(MOORSIM_TEST_TMPDIR "${CMAKE_BINARY_DIR}/tmp")
  file(MAKE_DIRECTORY "${MOORSIM_TEST_TMPDIR}")
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests/support)  # before src/: the unit tests beside each area link it
endif()

add_subdirectory(src)
if(MOORSIM_BUILD_APPS)
  add_subdirectory(apps/moorsim)
endif()

if(MOORSIM_BUILD_PYTHON)
  add_subdirectory(bindings/python)
endif()
add_subdirectory(bindings/c)
add_subdirectory(bindings/moordyn)  # MoorDyn's C API on moorsim (docs/migration.md)
add_subdirectory(bindings/fortran)
add_subdirectory(examples)

if(MOORSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(MOORSIM_BUILD_FUZZ OR MOORSIM_BUILD_TESTS)
  add_subdirectory(fuzz)  # the libFuzzer targets, or their replay over the seeds and regressions
endif()
if(MOORSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# Install: the public headers, the library and an exported CMake package.
install(DIRECTORY include/moorsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS moorsim moorsim_model moorsim_waves moorsim_statics moorsim_dynamics moorsim_module moorsim_io moorsim_run moorsim_options
        EXPORT moorsimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT moorsimTargets NAMESPACE moorsim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/moorsim)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/moorsimConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/moorsimConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/moorsim)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/moorsimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/moorsimConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/moorsimConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/moorsim)
