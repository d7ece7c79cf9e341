# Linux drivers of hal/ devices: the evdev gamepad (the teacher's pad on the host and on the robot).
add_library(leash_hal_linux STATIC evdev_decoder.cpp evdev_gamepad.cpp)
target_link_libraries(leash_hal_linux PUBLIC leash_hal PRIVATE leash_warnings)
