# The CAN protocol of docs/can/leash.dbc as C++: plain message structs, encode to and decode from fixed 8-byte frames.
# No OS headers and no allocation, so tests, fuzzers, the emulator and the SocketCAN drivers share it.
add_library(leash_can_codec STATIC
  codec/codec_result.cpp
  codec/odrive_messages.cpp
  codec/io_node_messages.cpp)
target_include_directories(leash_can_codec PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_can_codec PRIVATE leash_warnings)
