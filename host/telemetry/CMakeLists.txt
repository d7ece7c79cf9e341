# Telemetry over Cyclone DDS (docs/telemetry.md): the IDL types, compiled by idlc at build time, and the
# publisher the controller's loop hands its samples to.
enable_language(C)
find_package(CycloneDDS 0.10 REQUIRED)
find_package(Threads REQUIRED)

# ROS 2 types are plain (final) CDR structs.
# NO_TYPE_INFO (idlc -t): no XTypes type information in the descriptors. Cyclone 0.10.2 then matches a peer's
# reader by type name alone and never asks for its type objects; the handling of a type-lookup reply crashes
# (NULL dereference on dq.builtins) when the peer's type holds a kind 0.10.2 cannot parse, such as the uint8 of
# every ROS 2 message with a uint8 field declared by a newer stack (docs/telemetry.md, "Peers with newer DDS").
idlc_generate(TARGET leash_telemetry_idl FILES idl/ros_types.idl idl/leash_types.idl
  INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/idl DEFAULT_EXTENSIBILITY final NO_TYPE_INFO)

# The generated C, compiled once (idlc_generate's target is an INTERFACE library that would compile it into
# every consumer); not our code, so without leash_warnings, and its headers come in as SYSTEM.
add_library(leash_telemetry_messages STATIC)
target_link_libraries(leash_telemetry_messages PRIVATE leash_telemetry_idl PUBLIC CycloneDDS::ddsc)
target_include_directories(leash_telemetry_messages SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})

add_library(leash_telemetry STATIC dds_topics.cpp dds_participant.cpp dds_security.cpp message_mapping.cpp
  telemetry_publisher.cpp controller_adapter.cpp remote_command.cpp remote_joystick.cpp remote_joy_reader.cpp remote_joy_writer.cpp
  shared_telemetry_rings.cpp telemetry_bridge.cpp)
target_link_libraries(leash_telemetry PUBLIC leash_telemetry_messages leash_hal leash_firmware Threads::Threads
  PRIVATE leash_host_memory_file leash_warnings)
# DDS Security's plugins, loaded by Cyclone at run time from these paths (docs/telemetry.md, "Remote teaching").
target_compile_definitions(leash_telemetry PRIVATE
  LEASH_DDS_SECURITY_AUTH_LIBRARY="$<TARGET_FILE:CycloneDDS::dds_security_auth>"
  LEASH_DDS_SECURITY_AC_LIBRARY="$<TARGET_FILE:CycloneDDS::dds_security_ac>"
  LEASH_DDS_SECURITY_CRYPTO_LIBRARY="$<TARGET_FILE:CycloneDDS::dds_security_crypto>")
add_dependencies(leash_telemetry leash_telemetry_idl_generate)

# The DDS writer in a process of its own (telemetry_bridge.hpp), built beside leash_runtime, which looks for it
# next to itself (installed, both are in bin/).
find_package(CLI11 REQUIRED)
add_executable(leash_telemetry_bridge bridge/leash_telemetry_bridge.cpp)
target_link_libraries(leash_telemetry_bridge PRIVATE leash_telemetry CLI11::CLI11 leash_warnings)
set_target_properties(leash_telemetry_bridge PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/host/runtime)
# The CLI11 false positive of hal/can/CMakeLists.txt (GCC 12 at -O2).
set_source_files_properties(bridge/leash_telemetry_bridge.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
