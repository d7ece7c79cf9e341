# The CAN transport's parts and the drivers and emulated devices on a fake bus (no sockets).
leash_add_test(test_can_drivers LABEL unit
  SOURCES test_tx_queue.cpp test_frame_dispatcher.cpp test_error_frames.cpp test_periodic_frame_watch.cpp
          test_io_node_drivers.cpp test_wheel_motors.cpp test_emulated_devices.cpp
          test_random_frames.cpp
  LIBRARIES leash_can_drivers leash_can_emulator_devices)
