# The CAN bridge's camera frame file (hal/linux/shared_frame*), both sides.
leash_add_test(test_shared_frame LABEL unit SOURCES test_shared_frame.cpp LIBRARIES leash_hal_linux)
