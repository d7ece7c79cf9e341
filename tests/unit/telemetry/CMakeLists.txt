leash_add_test(test_telemetry LABEL unit
  SOURCES test_spsc_queue.cpp test_controller_adapter.cpp test_message_mapping.cpp test_remote_command.cpp
    test_latest_value.cpp
  LIBRARIES leash_telemetry)

# The ROS 2 .msg files say what the IDL says.
add_test(NAME telemetry_msg_files_match_idl COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_msg_files.py
  ${LEASH_SOURCE_ROOT}/host/telemetry/idl/leash_types.idl ${LEASH_SOURCE_ROOT}/host/telemetry/msg/leash_msgs)
set_tests_properties(telemetry_msg_files_match_idl PROPERTIES LABELS unit)

# The MCAP recorder's parts: its schemas and writer (Catch2), and its files read back by PyPI's mcap (venv).
leash_add_test(test_mcap LABEL unit SOURCES test_mcap.cpp LIBRARIES leash_telemetry_mcap)
add_executable(mcap_writer_sample mcap_writer_sample.cpp)
target_link_libraries(mcap_writer_sample PRIVATE leash_telemetry_mcap leash_warnings)
target_include_directories(mcap_writer_sample PRIVATE ${LEASH_SOURCE_ROOT})
add_test(NAME test_mcap_writer COMMAND ${LEASH_VENV_PYTHON} -m unittest -v test_mcap_writer
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(test_mcap_writer PROPERTIES LABELS unit TIMEOUT 120
  ENVIRONMENT "MCAP_WRITER_SAMPLE=$<TARGET_FILE:mcap_writer_sample>")
