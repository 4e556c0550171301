moorsim_add_library(moorsim_io SOURCES text.cpp map_deck.cpp deck.cpp DEPS moorsim_dynamics moorsim_statics moorsim_model)
if(MOORSIM_BUILD_TESTS)
  moorsim_add_test(map_deck_test SOURCES map_deck_test.cpp DEPS moorsim_io LABELS unit)
endif()
