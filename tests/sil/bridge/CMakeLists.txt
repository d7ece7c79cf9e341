# The CAN bridge end to end on a bus in memory (sim/bridge, docs/can/bridge.md).
leash_add_test(test_can_bridge LABEL sil SOURCES test_can_bridge.cpp LIBRARIES leash_sim_bridge_lib)
