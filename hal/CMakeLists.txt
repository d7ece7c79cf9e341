# Device interfaces between the controller's plain types (firmware/io) and the drivers that implement them
# (hal/can, hal/linux, sim/). Depends on firmware's plain types only.
add_library(leash_hal STATIC robot_io.cpp)
target_include_directories(leash_hal PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_hal PUBLIC leash_firmware PRIVATE leash_warnings)

add_subdirectory(can)
find_package(Threads REQUIRED)
add_subdirectory(linux)
