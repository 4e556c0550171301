moorsim_add_library(moorsim_dynamics SOURCES options.cpp lumped_mass.cpp DEPS moorsim_statics moorsim_model)
if(MOORSIM_BUILD_TESTS)
  moorsim_add_test(lumped_mass_test SOURCES lumped_mass_test.cpp DEPS moorsim_dynamics LABELS unit)
endif()
