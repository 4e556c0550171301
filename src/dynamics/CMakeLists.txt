moorsim_add_library(moorsim_dynamics SOURCES options.cpp axial.cpp rope.cpp failure.cpp lumped_mass.cpp body.cpp rod.cpp lumped_mass_statics.cpp bending.cpp implicit.cpp jacobian.cpp rigid_jacobian.cpp rigid_statics.cpp DEPS moorsim_statics moorsim_model moorsim_waves)
if(MOORSIM_BUILD_TESTS)
  moorsim_add_test(lumped_mass_test SOURCES lumped_mass_test.cpp failure_test.cpp rope_test.cpp DEPS moorsim_dynamics LABELS unit GROUP unit)
  moorsim_add_test(implicit_test SOURCES implicit_test.cpp DEPS moorsim_dynamics LABELS unit GROUP unit)
endif()
if(MOORSIM_BUILD_TESTS)
  # Also the module interface and the C API (libmoorsim_c, with its own hidden copy of the library).
  moorsim_add_test(no_allocation_test SOURCES no_allocation_test.cpp DEPS moorsim_dynamics moorsim_module moorsim_run moorsim_c
                   LABELS unit)
  # The test replaces operator new/delete with malloc/free counters; GCC 12 then warns about the pairing inside
  # the standard library's inlined code, which is what the replacement intends.
  target_compile_options(no_allocation_test PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-mismatched-new-delete>)
endif()
if(MOORSIM_BUILD_TESTS)
  moorsim_add_test(bending_test SOURCES bending_test.cpp DEPS moorsim_dynamics LABELS unit GROUP unit)
  moorsim_add_test(viv_test SOURCES viv_test.cpp DEPS moorsim_dynamics LABELS unit GROUP unit)
endif()
