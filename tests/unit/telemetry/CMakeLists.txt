leash_add_test(test_telemetry LABEL unit
  SOURCES test_spsc_queue.cpp test_controller_adapter.cpp test_message_mapping.cpp test_remote_command.cpp
    test_latest_value.cpp
  LIBRARIES leash_telemetry)

# The ROS 2 .msg files say what the IDL says.
add_test(NAME telemetry_msg_files_match_idl COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_msg_files.py
  ${LEASH_SOURCE_ROOT}/host/telemetry/idl/leash_types.idl ${LEASH_SOURCE_ROOT}/docs/telemetry/msg)
set_tests_properties(telemetry_msg_files_match_idl PROPERTIES LABELS unit)
