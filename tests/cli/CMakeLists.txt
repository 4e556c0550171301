# Tests of the moorsim command-line tool: pytest runs the built executable (label "cli").
add_test(NAME cli_statics
         COMMAND ${MOORSIM_PYTHON} -m pytest -q ${CMAKE_CURRENT_SOURCE_DIR} -p no:cacheprovider)
set_tests_properties(cli_statics PROPERTIES
  LABELS cli
  ENVIRONMENT "MOORSIM_EXE=$<TARGET_FILE:moorsim_cli>;MOORSIM_SHARED_DIR=${MOORSIM_SHARED_DIR};MOORSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
