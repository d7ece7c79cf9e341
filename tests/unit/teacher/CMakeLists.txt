leash_add_test(test_teacher LABEL unit SOURCES test_teacher.cpp test_varied_teacher.cpp LIBRARIES leash_sim_teacher)
