# SocketCAN tests, run inside the vcan VM (vm/, docs/vcan.md); each joins the one boot of the ctest test "vcan".
add_library(leash_vcan_socket STATIC raw_can_socket.cpp)
target_link_libraries(leash_vcan_socket PUBLIC Catch2::Catch2 PRIVATE leash_warnings)
target_include_directories(leash_vcan_socket PUBLIC ${LEASH_SOURCE_ROOT})

leash_add_vcan_test(test_vcan_socket SOURCES test_vcan_socket.cpp LIBRARIES leash_vcan_socket)
leash_add_vcan_test(can_utils_sanity SCRIPT can_utils_sanity.sh)
