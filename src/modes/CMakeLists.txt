# Linearization and modal analysis of the lumped-mass model (include/moorsim/modes.hpp). Installed into the same
# export set as the other library targets (the root CMakeLists.txt), which moorsim::moorsim links.
moorsim_add_library(moorsim_modes SOURCES modes.cpp DEPS moorsim_dynamics moorsim_statics moorsim_model)
install(TARGETS moorsim_modes
        EXPORT moorsimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(MOORSIM_BUILD_TESTS)
  moorsim_add_test(modes_test SOURCES modes_test.cpp DEPS moorsim_modes LABELS unit GROUP unit)
endif()
