# Shared compile settings, carried by an INTERFACE target rather than global flags.
add_library(moorsim_options INTERFACE)
add_library(moorsim::options ALIAS moorsim_options)
target_compile_features(moorsim_options INTERFACE cxx_std_20)
target_compile_options(moorsim_options INTERFACE
  $<BUILD_INTERFACE:-Wall -Wextra -Wshadow -Wnon-virtual-dtor -Wpedantic>
  $<$<BOOL:${MOORSIM_WERROR}>:$<BUILD_INTERFACE:-Werror>>)
# The linker: lld when installed (MOORSIM_LLD), for every target linked below, C++, C and Fortran. The build links
# about 30 programs and libraries against the static libraries (40 with the sanitizers), and after an edit of a
# library source it relinks them all: lld linked moorsim_unit_tests in 0.13 CPU-s against GNU ld's 0.73 (Release,
# 2026-12-21).
option(MOORSIM_LLD "Link with lld (-fuse-ld=lld) when the compiler accepts it" ON)
if(MOORSIM_LLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX -fuse-ld=lld MOORSIM_HAVE_LLD)
  if(MOORSIM_HAVE_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()
# ASan + UBSan (MOORSIM_SANITIZE, and the fuzz build), one definition for every target: moorsim_options
# carries them to the C++ targets; the C example and the Fortran programs, which do not use
# moorsim_options (its flags are C++ ones), add them themselves.
set(MOORSIM_SANITIZER_COMPILE_FLAGS)
set(MOORSIM_SANITIZER_LINK_FLAGS)
if(MOORSIM_SANITIZE OR MOORSIM_BUILD_FUZZ)
  set(MOORSIM_SANITIZER_COMPILE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
                                      -fno-omit-frame-pointer)
  set(MOORSIM_SANITIZER_LINK_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all)
  target_compile_options(moorsim_options INTERFACE $<BUILD_INTERFACE:${MOORSIM_SANITIZER_COMPILE_FLAGS}>)
  target_link_options(moorsim_options INTERFACE $<BUILD_INTERFACE:${MOORSIM_SANITIZER_LINK_FLAGS}>)
endif()
if(MOORSIM_BUILD_FUZZ)
  # Coverage instrumentation for libFuzzer on every library target; the fuzz targets (fuzz/) link
  # the fuzzer's main.
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MOORSIM_BUILD_FUZZ needs Clang (configure with CC=clang CXX=clang++)")
  endif()
  # Full libFuzzer coverage (edge counters, comparison and indirect-call tracing), or with
  # MOORSIM_FUZZ_EDGES_ONLY the edge counters alone: the test suite's combined sanitizer and fuzz
  # build, whose tests run the instrumented library too (with the full tracing, every integer
  # comparison calls into the runtime: those tests took 262 s instead of 160 s, 2026-12-20).
  if(MOORSIM_FUZZ_EDGES_ONLY)
    set(_moorsim_coverage -fsanitize-coverage=inline-8bit-counters,pc-table)
  else()
    set(_moorsim_coverage -fsanitize=fuzzer-no-link)
  endif()
  target_compile_options(moorsim_options INTERFACE $<BUILD_INTERFACE:${_moorsim_coverage}>)
endif()

# moorsim_unity(TARGET): with MOORSIM_UNITY_BUILD, compiles TARGET's sources as unity sources of at
# most half its sources each, so that the two cores of a build -j2 both have one. A unity source
# parses the Eigen, fmt and standard headers once and instantiates each template once for its batch.
function(moorsim_unity target)
  if(NOT MOORSIM_UNITY_BUILD)
    return()
  endif()
  get_target_property(_sources ${target} SOURCES)
  list(FILTER _sources INCLUDE REGEX "\\.cpp$")
  list(LENGTH _sources _count)
  math(EXPR _batch "(${_count} + 1) / 2")
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${_batch})
endfunction()

# moorsim_add_library(NAME SOURCES ... DEPS ...): one area of src/ as a static library.
function(moorsim_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
    PRIVATE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
  target_link_libraries(${name} PUBLIC moorsim_options ${ARG_DEPS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  moorsim_unity(${name})
endfunction()

# moorsim_test_settings(NAME): the compile settings of every test program, identical across them so
# that they can share one precompiled header (moorsim_test_pch, tests/support/CMakeLists.txt).
function(moorsim_test_settings name)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE moorsim_test_support GTest::gtest fmt::fmt Eigen3::Eigen moorsim_options)
  # The test code itself at -O0 in the other builds (the libraries it tests keep theirs: -O3 in Release): it compiles
  # in about 60% of its -O1 time, and the tests spend their time in the libraries. Under the sanitizers
  # (MOORSIM_SANITIZE) at the libraries' -O1: a library function that does not inline one of Eigen's templates calls
  # an out-of-line copy, and the linker keeps the first copy it reads, a test object's. At -O0 with ASan every
  # accessor in such a copy (rows(), coeff(), the evaluators) was a call of its own: the line loop of
  # LumpedMass.FreePointHangsUnderItsLine spent 4% of its time in the library's code (perf, 2026-12-22). In Release
  # GCC's -O3 inlines nearly all of them (body.hpp: RigidSystem::dynamics is flattened for the rest).
  if(NOT MOORSIM_SANITIZE)
    target_compile_options(${name} PRIVATE -O0)
  endif()
endfunction()

# moorsim_add_test(NAME SOURCES ... DEPS ... LABELS ... [GROUP G]): GoogleTest sources registered with CTest. With
# GROUP (and MOORSIM_TEST_GROUPS), the sources join one test program per group, moorsim_G_tests, rather than a
# program of their own: fewer programs to link and to list in two builds (each link of a test program against the
# libraries took 2-4 s), and fewer to relink after an edit of a library. Every group's sources share its labels.
# Without GROUP (a test that replaces operator new, or needs a process of its own), NAME is its own program.
function(moorsim_add_test name)
  cmake_parse_arguments(ARG "" "GROUP" "SOURCES;DEPS;LABELS" ${ARGN})
  # gtest_discover_tests cannot pass a list in PROPERTIES (it splits "validation;nosan" into a label
  # and a stray property), so several labels are joined into one, "validation_nosan": ctest's -L and
  # -LE match labels as regular expressions, so "-L validation" and "-LE nosan" both still select it.
  list(JOIN ARG_LABELS "_" _labels)
  if(ARG_GROUP AND MOORSIM_TEST_GROUPS)
    set(_target moorsim_${ARG_GROUP}_tests)
    if(NOT TARGET ${_target})
      moorsim_add_test_program(${_target} "${_labels}")
      set_property(GLOBAL PROPERTY MOORSIM_TEST_GROUP_LABELS_${ARG_GROUP} "${_labels}")
    else()
      get_property(_group_labels GLOBAL PROPERTY MOORSIM_TEST_GROUP_LABELS_${ARG_GROUP})
      if(NOT _group_labels STREQUAL _labels)
        message(FATAL_ERROR "moorsim_add_test(${name}): labels '${_labels}' differ from group ${ARG_GROUP}'s "
                            "'${_group_labels}'")
      endif()
    endif()
    list(TRANSFORM ARG_SOURCES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
    target_sources(${_target} PRIVATE ${ARG_SOURCES})
    target_link_libraries(${_target} PRIVATE ${ARG_DEPS})
  else()
    moorsim_add_test_program(${name} "${_labels}" ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  endif()
endfunction()

# moorsim_add_test_program(NAME LABELS SOURCES...): the test executable itself. Its test cases are listed when ctest
# starts (DISCOVERY_MODE PRE_TEST), not by running every program at the end of its build. They run with TMPDIR set
# to the build's own folder (MOORSIM_TEST_TMPDIR): the tests write their scratch files (r-test case copies and
# their outputs, checkpoints) under std::filesystem::temp_directory_path() by fixed names, and in /tmp the runs of
# other builds on the same machine overwrote them (MoorDynValidation.BodiesAndRodsOnThreeLines read 372 rows of
# 599 while another clone ran it, 2026-12-21). NO_PRETTY_VALUES: a parametrized test's name without GoogleTest's
# "  # GetParam() = ..." (ctest 3.25 reads its timing history up to the first space of a name, so that such tests
# never had one; a parameter printed as bytes also changed with every run).
function(moorsim_add_test_program name labels)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  moorsim_test_settings(${name})
  if(MOORSIM_TEST_PCH)
    target_precompile_headers(${name} REUSE_FROM moorsim_test_pch)
    if(TARGET moorsim_test_pch_sum)
      add_dependencies(${name} moorsim_test_pch_sum)
    endif()
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST NO_PRETTY_VALUES
                       PROPERTIES LABELS "${labels}" ENVIRONMENT "TMPDIR=${MOORSIM_TEST_TMPDIR}")
endfunction()

# moorsim_c_program(NAME SOURCES...): a C99 program (the caller enables C) with the project's warnings, libm and,
# with the sanitizers, their flags (linked by clang++ under Clang: its C driver links only the C part of UBSan's
# runtime, and the libraries beneath are C++). The caller links the library it uses.
function(moorsim_c_program name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(${name} PRIVATE
    $<$<C_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow>
    $<$<AND:$<C_COMPILER_ID:GNU,Clang>,$<BOOL:${MOORSIM_WERROR}>>:-Werror>)
  if(MOORSIM_SANITIZER_LINK_FLAGS)
    target_compile_options(${name} PRIVATE ${MOORSIM_SANITIZER_COMPILE_FLAGS})
    target_link_options(${name} PRIVATE ${MOORSIM_SANITIZER_LINK_FLAGS})
    if(CMAKE_C_COMPILER_ID STREQUAL "Clang")
      set_target_properties(${name} PROPERTIES LINKER_LANGUAGE CXX)
    endif()
  endif()
  find_library(MOORSIM_LIBM m)
  target_link_libraries(${name} PRIVATE $<$<BOOL:${MOORSIM_LIBM}>:${MOORSIM_LIBM}>)
endfunction()
