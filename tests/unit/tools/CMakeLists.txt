add_test(NAME test_sil_seeds COMMAND /usr/bin/python3 -m unittest -v test_sil_seeds WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(test_sil_seeds PROPERTIES LABELS unit ENVIRONMENT "LEASH_SIL_SEEDS=${LEASH_SOURCE_ROOT}/host/tools/sil_seeds.py")
# The CAN bus-load arithmetic (host/tools/can_bus_load.py); stdlib only, the DBC itself is read in the benchmark.
add_test(NAME test_can_bus_load COMMAND /usr/bin/python3 -m unittest -v test_can_bus_load
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(test_can_bus_load PROPERTIES LABELS unit
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;LEASH_CAN_BUS_LOAD=${LEASH_SOURCE_ROOT}/host/tools/can_bus_load.py")
# The results page's script (host/tools/results.py) against stand-ins for leash_sil and leash_world_gen.
add_test(NAME test_results COMMAND /usr/bin/python3 -m unittest -v test_results WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(test_results PROPERTIES LABELS unit
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;LEASH_RESULTS=${LEASH_SOURCE_ROOT}/host/tools/results.py")
