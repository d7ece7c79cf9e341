# The CAN bridge end to end on a bus in memory (sim/bridge, docs/can/bridge.md).
leash_add_test(test_can_bridge LABEL sil SOURCES test_can_bridge.cpp LIBRARIES leash_sim_bridge_lib leash_sim_report)

# Bad input to the programs: a message naming what is wrong (and exit code 2, checked in the vcan test).
add_test(NAME leash_sim_bridge_rejects_a_missing_world
  COMMAND leash_sim_bridge --world ${CMAKE_CURRENT_BINARY_DIR}/no-such-world.yaml)
set_tests_properties(leash_sim_bridge_rejects_a_missing_world PROPERTIES LABELS sil
  PASS_REGULAR_EXPRESSION "no-such-world.yaml: cannot read the world file")
add_test(NAME leash_sim_bridge_rejects_an_unwritable_frame_file
  COMMAND leash_sim_bridge --frames ${CMAKE_CURRENT_BINARY_DIR}/no-such-folder/frames)
set_tests_properties(leash_sim_bridge_rejects_an_unwritable_frame_file PROPERTIES LABELS sil
  PASS_REGULAR_EXPRESSION "camera frame file: open .*no-such-folder/frames.new: No such file or directory")
