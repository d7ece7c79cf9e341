leash_add_test(test_telemetry LABEL unit
  SOURCES test_spsc_queue.cpp test_controller_adapter.cpp test_message_mapping.cpp
  LIBRARIES leash_telemetry)
