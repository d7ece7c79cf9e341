# leash_telemetry: list, echo and record the robot's DDS topics, and teach it remotely (docs/telemetry.md).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_library(leash_telemetry_json STATIC message_json.cpp)
target_link_libraries(leash_telemetry_json PUBLIC leash_telemetry nlohmann_json::nlohmann_json PRIVATE leash_warnings)
add_library(leash_telemetry_teach STATIC teach.cpp)
target_link_libraries(leash_telemetry_teach PUBLIC leash_telemetry leash_hal_linux
  PRIVATE nlohmann_json::nlohmann_json leash_warnings)
# The target is leash_telemetry_tool (leash_telemetry is the library); the program is leash_telemetry.
add_executable(leash_telemetry_tool leash_telemetry_main.cpp)
set_target_properties(leash_telemetry_tool PROPERTIES OUTPUT_NAME leash_telemetry)
target_link_libraries(leash_telemetry_tool PRIVATE leash_telemetry_json leash_telemetry_teach CLI11::CLI11 leash_warnings)
