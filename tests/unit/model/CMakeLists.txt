leash_add_test(test_model LABEL unit
  SOURCES test_wrong_action_detection.cpp test_contexts.cpp test_wrong_action_memory.cpp test_inhibition.cpp
          test_contextual_vigilance.cpp test_place_cells.cpp test_action_evaluation.cpp test_couples.cpp
  LIBRARIES leash_firmware)
