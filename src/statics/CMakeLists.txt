moorsim_add_library(moorsim_statics SOURCES catenary.cpp network.cpp stiffness.cpp DEPS moorsim_model)
if(MOORSIM_BUILD_TESTS)
  moorsim_add_test(catenary_test SOURCES catenary_test.cpp DEPS moorsim_statics LABELS unit)
  # network_test added below once written
endif()
