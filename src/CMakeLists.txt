add_subdirectory(model)
add_subdirectory(statics)
add_subdirectory(io)

# The whole C++ library: moorsim::moorsim.
add_library(moorsim INTERFACE)
add_library(moorsim::moorsim ALIAS moorsim)
target_link_libraries(moorsim INTERFACE moorsim_io moorsim_statics moorsim_model)
