# The figure tool (host/plots/leash_plot.py): Python stdlib unittest, run with Debian's python3 (python3-matplotlib).
add_test(NAME test_leash_plot COMMAND /usr/bin/python3 -m unittest -v test_leash_plot WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(test_leash_plot PROPERTIES LABELS unit ENVIRONMENT "LEASH_PLOT=${LEASH_SOURCE_ROOT}/host/plots/leash_plot.py")
