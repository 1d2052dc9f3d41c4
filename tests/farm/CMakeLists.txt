# frep_farm (farm/, Python on Dask distributed) on a LocalCluster of 2 worker processes:
# frames identical to a serial frep animate, a killed worker, a rerun, a stitched poster, and
# the errors. Needs Debian's python3-distributed (scripts/setup.sh installs it).
find_program(FREP_FARM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FREP_FARM_PYTHON)
  find_program(FREP_FARM_PYTHON NAMES python3)
endif()
add_test(NAME farm_tests
  COMMAND ${FREP_FARM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/farm_test.py -v)
set_tests_properties(farm_tests PROPERTIES LABELS render TIMEOUT 900
  ENVIRONMENT "FREP_BIN=$<TARGET_FILE:frep>;FREP_ASSETS=${PROJECT_SOURCE_DIR}/assets;PYTHONPATH=${PROJECT_SOURCE_DIR}/farm;PYTHONDONTWRITEBYTECODE=1;LP_NUM_THREADS=1")
