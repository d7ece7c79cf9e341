# The CAN protocol of docs/can/leash.dbc as C++: plain message structs, encode to and decode from fixed 8-byte frames.
# No OS headers and no allocation, so tests, fuzzers, the emulator and the SocketCAN drivers share it.
add_library(leash_can_codec STATIC
  codec/codec_result.cpp
  codec/io_node_messages.cpp)
target_include_directories(leash_can_codec PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_can_codec PRIVATE leash_warnings)

# The SocketCAN transport (docs/can/drivers.md): a raw socket, its filters, error frames, TX deadlines, counters.
add_library(leash_can_transport STATIC
  transport/bound_can_socket.cpp
  transport/error_frames.cpp
  transport/frame_dispatcher.cpp
  transport/socketcan_transport.cpp
  transport/subscribe_or_throw.cpp
  transport/tx_queue.cpp)
target_include_directories(leash_can_transport PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_can_transport PUBLIC leash_can_codec PRIVATE leash_warnings)

# One driver per device of hal/ on the transport (docs/can/drivers.md).
add_library(leash_can_drivers STATIC
  drivers/can_compass.cpp
  drivers/can_gripper.cpp
  drivers/can_joystick.cpp
  drivers/can_pan_servo.cpp
  drivers/can_ultrasonic.cpp
  drivers/can_wheel_motors.cpp
  drivers/io_node_heartbeat.cpp
  drivers/odrive_axis.cpp
  drivers/odrive_emergency_stop.cpp)
target_include_directories(leash_can_drivers PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_can_drivers PUBLIC leash_can_transport leash_hal PRIVATE leash_warnings)

# The device side of the ODrive axes and the IO node, and the emulator that plays them (docs/can/drivers.md);
# the simulator's CAN bridge reuses the devices.
add_library(leash_can_emulator_devices STATIC
  emulator/emulator.cpp
  emulator/io_node_device.cpp
  emulator/odrive_axis_device.cpp)
target_include_directories(leash_can_emulator_devices PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_can_emulator_devices PUBLIC leash_can_drivers PRIVATE leash_warnings)

find_package(CLI11 REQUIRED)
add_executable(leash_can_emulator emulator/emulator_main.cpp)
target_link_libraries(leash_can_emulator PRIVATE leash_can_emulator_devices CLI11::CLI11 leash_warnings)
# GCC 12 at -O2 reports a "potential null pointer dereference" inside CLI11's option-name splitting
# (CLI::detail::split, inlined into main) for any App with one option; a false positive in the library's code.
set_source_files_properties(emulator/emulator_main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
