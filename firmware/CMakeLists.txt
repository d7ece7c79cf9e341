# The controller: portable C++20, fixed memory, Eigen only. No OS headers, no threads, no clocks, no I/O
# (tests/unit/firmware_dependency_rule checks this).
add_library(leash_firmware STATIC)
target_include_directories(leash_firmware PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_firmware PUBLIC Eigen3::Eigen PRIVATE leash_warnings)

add_subdirectory(io)
add_subdirectory(vision)
add_subdirectory(model)
add_subdirectory(control)
add_subdirectory(memory)
