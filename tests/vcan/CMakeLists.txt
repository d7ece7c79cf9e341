# SocketCAN tests, run inside the vcan VM (vm/, docs/vcan.md); each joins the one boot of the ctest test "vcan".
add_library(leash_vcan_socket STATIC raw_can_socket.cpp)
target_link_libraries(leash_vcan_socket PUBLIC Catch2::Catch2 PRIVATE leash_warnings)
target_include_directories(leash_vcan_socket PUBLIC ${LEASH_SOURCE_ROOT})

leash_add_vcan_test(test_vcan_socket SOURCES test_vcan_socket.cpp LIBRARIES leash_vcan_socket)
leash_add_vcan_test(can_utils_sanity SCRIPT can_utils_sanity.sh)

# The harness's host-side parts (modinfo, module order, ldd output, the initramfs archive, the console protocol).
add_test(NAME test_vcan_harness COMMAND /usr/bin/python3 -m unittest -v test_vcan_harness
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/vm)
set_tests_properties(test_vcan_harness PROPERTIES LABELS unit)
