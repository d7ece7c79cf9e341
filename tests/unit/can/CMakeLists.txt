# The CAN codec (hal/can/codec): packing, node ids, every message of both protocols.
leash_add_test(test_can_codec LABEL unit
  SOURCES test_frame_packing.cpp test_node_ids.cpp test_odrive_messages.cpp test_io_node_messages.cpp
          test_every_message.cpp ${LEASH_SOURCE_ROOT}/tests/support/allocation_counter.cpp
  LIBRARIES leash_can_codec)

# The C++ half of the cantools cross-checks: JSON signal values in, frames out, and back.
find_package(nlohmann_json 3 REQUIRED)
add_executable(can_codec_frames can_codec_frames.cpp)
find_package(CLI11 REQUIRED)
target_link_libraries(can_codec_frames PRIVATE leash_can_codec leash_warnings nlohmann_json::nlohmann_json CLI11::CLI11)
# The CLI11 false positive of hal/can/CMakeLists.txt (GCC 12 at -O2).
set_source_files_properties(can_codec_frames.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
target_include_directories(can_codec_frames PRIVATE ${LEASH_SOURCE_ROOT})

set(can_crosscheck_environment
  "PYTHONDONTWRITEBYTECODE=1"
  "LEASH_CAN_TOOL=$<TARGET_FILE:can_codec_frames>"
  "LEASH_CAN_DBC=${LEASH_SOURCE_ROOT}/docs/can/leash.dbc")
add_test(NAME test_can_dbc_crosscheck
  COMMAND ${LEASH_VENV_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_can_dbc_crosscheck.py -v)
set_tests_properties(test_can_dbc_crosscheck PROPERTIES LABELS unit ENVIRONMENT "${can_crosscheck_environment}")
# ODrive's own DBC sits at ../shared/reference/odrive-cansimple.dbc beside the repository, when it is there;
# without it the test is skipped (77).
set(LEASH_ODRIVE_REFERENCE_DBC "${LEASH_SOURCE_ROOT}/../shared/reference/odrive-cansimple.dbc"
  CACHE FILEPATH "ODrive's odrive-cansimple.dbc, for the optional reference cross-check")
add_test(NAME test_can_odrive_reference
  COMMAND ${LEASH_VENV_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_can_odrive_reference.py -v)
set_tests_properties(test_can_odrive_reference PROPERTIES LABELS unit SKIP_RETURN_CODE 77
  ENVIRONMENT "${can_crosscheck_environment};LEASH_ODRIVE_DBC=${LEASH_ODRIVE_REFERENCE_DBC}")
