# Validation against ../shared/validation and closed-form results (see README.md here).
moorsim_add_test(catenary_validation_test SOURCES catenary_validation_test.cpp DEPS moorsim_statics
                 LABELS validation)
moorsim_add_test(map_validation_test SOURCES map_validation_test.cpp DEPS moorsim_io LABELS validation)
moorsim_add_test(lumped_mass_validation_test SOURCES lumped_mass_validation_test.cpp DEPS moorsim_dynamics
                 LABELS validation)
moorsim_add_test(moordyn_validation_test SOURCES moordyn_validation_test.cpp DEPS moorsim_io LABELS validation)
moorsim_add_test(dynamic_cases_test SOURCES dynamic_cases_test.cpp DEPS moorsim_io LABELS validation)
moorsim_add_test(modes_validation_test SOURCES modes_validation_test.cpp DEPS moorsim_io moorsim_modes
                 LABELS validation)
moorsim_add_test(bending_validation_test SOURCES bending_validation_test.cpp DEPS moorsim_io LABELS validation)
moorsim_add_test(implicit_validation_test SOURCES implicit_validation_test.cpp DEPS moorsim_io
                 LABELS validation)
moorsim_add_test(lowe_langley_test SOURCES lowe_langley_test.cpp DEPS moorsim_io LABELS validation)
