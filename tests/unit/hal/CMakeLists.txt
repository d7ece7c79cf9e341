leash_add_test(test_hal LABEL unit SOURCES test_robot_io.cpp test_camera_frame_latch.cpp LIBRARIES leash_hal)
# The webcam: OpenCV picture to GrayImage, and the V4L2 camera's errors (no /dev/video here).
leash_add_test(test_v4l2_camera LABEL unit SOURCES test_v4l2_camera.cpp LIBRARIES leash_hal_v4l2)
leash_add_test(test_evdev_joystick LABEL unit SOURCES test_evdev_joystick.cpp LIBRARIES leash_hal_linux)
