add_test(NAME test_sil_seeds COMMAND /usr/bin/python3 -m unittest -v test_sil_seeds WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(test_sil_seeds PROPERTIES LABELS unit ENVIRONMENT "LEASH_SIL_SEEDS=${LEASH_SOURCE_ROOT}/host/tools/sil_seeds.py")
