# leash_telemetry: list, echo and record the robot's DDS topics, and teach it remotely (docs/telemetry.md).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
add_library(leash_telemetry_json STATIC message_json.cpp)
target_link_libraries(leash_telemetry_json PUBLIC leash_telemetry nlohmann_json::nlohmann_json PRIVATE leash_warnings)
add_library(leash_telemetry_teach STATIC teach.cpp)
target_link_libraries(leash_telemetry_teach PUBLIC leash_telemetry leash_hal_linux
  PRIVATE nlohmann_json::nlohmann_json leash_warnings)

# The ROS 2 .msg files, built into the recorder for its MCAP schemas: one entry "package/Name" per file of
# host/telemetry/msg/<package>/<Name>.msg. Configure-time, so a changed or new .msg file re-runs it.
file(GLOB msg_files CONFIGURE_DEPENDS ${LEASH_SOURCE_ROOT}/host/telemetry/msg/*/*.msg)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${msg_files})
set(LEASH_MSG_ENTRIES "")
list(LENGTH msg_files LEASH_MSG_COUNT)
foreach(msg_file IN LISTS msg_files)
  file(RELATIVE_PATH relative ${LEASH_SOURCE_ROOT}/host/telemetry/msg ${msg_file})
  string(REGEX REPLACE "\\.msg$" "" short_name "${relative}")
  file(READ ${msg_file} text)
  string(APPEND LEASH_MSG_ENTRIES "      {\"${short_name}\", R\"msg(${text})msg\"},\n")
endforeach()
configure_file(ros2msg_definitions.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/ros2msg_definitions.cpp @ONLY)

# MCAP recording: the file format, the schemas, and the recording of DDS readers into it.
add_library(leash_telemetry_mcap STATIC mcap_writer.cpp ros2msg_schema.cpp topic_readers.cpp mcap_recording.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/ros2msg_definitions.cpp)
target_link_libraries(leash_telemetry_mcap PUBLIC leash_telemetry PRIVATE ZLIB::ZLIB leash_warnings)

# The target is leash_telemetry_tool (leash_telemetry is the library); the program is leash_telemetry.
add_executable(leash_telemetry_tool leash_telemetry_main.cpp)
set_target_properties(leash_telemetry_tool PROPERTIES OUTPUT_NAME leash_telemetry)
target_link_libraries(leash_telemetry_tool PRIVATE leash_telemetry_json leash_telemetry_teach leash_telemetry_mcap
  CLI11::CLI11 leash_warnings)
