# Helpers shared by the test programs, compiled once (moorsim_add_test links them to every test).
add_library(moorsim_test_support STATIC pattern.cpp paths.cpp eigenvalues.cpp)
# The data folders as definitions of paths.cpp alone (support/paths.hpp), not of every test source: objects without
# absolute paths are shared by ccache across clones at other paths.
set_source_files_properties(paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "MOORSIM_SHARED_DIR=\"${MOORSIM_SHARED_DIR}\";MOORSIM_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
target_include_directories(moorsim_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(moorsim_test_support PUBLIC Eigen3::Eigen PRIVATE moorsim_options)
# GCC 12's <regex> trips -Wmaybe-uninitialized inside libstdc++ at -O2/-O3 (GCC bug 105562), which -Werror would
# turn into a failure. (The test programs themselves are compiled at -O0, where the warning does not run.)
target_compile_options(moorsim_test_support PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)

# The precompiled header every test program reuses (MOORSIM_TEST_PCH; tests/support/pch.hpp): built here (before
# src/, whose unit tests reuse it) with the settings of the test programs (moorsim_test_settings).
if(MOORSIM_TEST_PCH)
  add_library(moorsim_test_pch OBJECT pch.cpp)
  # The public headers' folder directly rather than through the libraries: linking them would make the header
  # wait for the whole library build.
  target_include_directories(moorsim_test_pch PRIVATE ${PROJECT_SOURCE_DIR}/include)
  moorsim_test_settings(moorsim_test_pch)
  target_precompile_headers(moorsim_test_pch PRIVATE <support/pch.hpp>)
  # With ccache (MOORSIM_CCACHE): a precompiled header records the size and checksum (GCC) or size and time (Clang)
  # of every header in it, and a TU whose header no longer matches silently re-includes it (GCC: "redefinition"
  # errors) or stops (Clang: "modified since the precompiled header was built"). ccache's preprocessor mode would
  # hand back a precompiled header built from a header that differs only in a comment, so this one compile uses its
  # depend mode, keyed on the headers' contents; Clang's header records no times, which would differ in every clone.
  if(MOORSIM_CCACHE_DEPEND_LAUNCHER)
    set_target_properties(moorsim_test_pch PROPERTIES CXX_COMPILER_LAUNCHER "${MOORSIM_CCACHE_DEPEND_LAUNCHER}")
  endif()
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    target_compile_options(moorsim_test_pch PRIVATE -Xclang -fno-pch-timestamp)
  endif()
  # The header's sum for ccache (CCACHE_PCH_EXTSUM, cmake/pch-sum.cmake), which the test objects hash instead of
  # the header and its absolute paths: written after the header and before any test program's sources compile
  # (moorsim_add_test_program depends on it), so that a clone at another path hits the cache.
  if(MOORSIM_CCACHE_DEPEND_LAUNCHER)
    set(_pch_dir ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/moorsim_test_pch.dir)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      set(_pch ${_pch_dir}/cmake_pch.hxx.gch)
    else()
      set(_pch ${_pch_dir}/cmake_pch.hxx.pch)
    endif()
    add_custom_target(moorsim_test_pch_sum
      COMMAND ${CMAKE_COMMAND} -DPCH=${_pch} -DDEPFILE=${_pch}.d -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}
              -DFLAGS=${_pch_dir}/flags.make "-DROOTS=${PROJECT_BINARY_DIR}$<SEMICOLON>${PROJECT_SOURCE_DIR}"
              -P ${PROJECT_SOURCE_DIR}/cmake/pch-sum.cmake
      VERBATIM)
    add_dependencies(moorsim_test_pch_sum moorsim_test_pch)
  endif()
endif()
