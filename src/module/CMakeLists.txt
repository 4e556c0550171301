# The module interface (paper Section 4): Init / UpdateStates / CalcOutput / End, linearization and
# checkpoints over explicit states. Depends on dynamics and statics, not on io.
moorsim_add_library(moorsim_module SOURCES module.cpp linearize.cpp checkpoint.cpp
                    DEPS moorsim_dynamics moorsim_statics moorsim_model)
if(MOORSIM_BUILD_TESTS)
  moorsim_add_test(module_test SOURCES module_test.cpp DEPS moorsim_module LABELS unit GROUP unit)
  moorsim_add_test(bending_module_test SOURCES bending_module_test.cpp DEPS moorsim_module LABELS unit GROUP unit)
endif()
