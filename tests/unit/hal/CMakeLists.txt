leash_add_test(test_hal LABEL unit SOURCES test_robot_io.cpp test_camera_frame_latch.cpp test_evdev_gamepad.cpp
  LIBRARIES leash_hal leash_hal_linux)
