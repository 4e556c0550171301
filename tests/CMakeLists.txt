add_subdirectory(validation)
if(MOORSIM_BUILD_APPS)
  add_subdirectory(cli)
endif()
