# frep animate and frep render --crop through the command line (Python unittest, Debian's
# python3): frames, slices, resume, atomic output, errors.
find_program(FREP_TEST_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FREP_TEST_PYTHON)
  find_program(FREP_TEST_PYTHON NAMES python3)
endif()
add_test(NAME animate_cli_tests
  COMMAND ${FREP_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/animate_cli_test.py -v)
set_tests_properties(animate_cli_tests PROPERTIES LABELS render
  ENVIRONMENT "FREP_BIN=$<TARGET_FILE:frep>;FREP_ASSETS=${PROJECT_SOURCE_DIR}/assets;PYTHONDONTWRITEBYTECODE=1;LP_NUM_THREADS=2")
