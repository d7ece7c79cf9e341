# SocketCAN tests, run inside the vcan VM (vm/, docs/vcan.md); each joins the one boot of the ctest test "vcan".
add_library(leash_vcan_socket STATIC raw_can_socket.cpp)
target_link_libraries(leash_vcan_socket PUBLIC Catch2::Catch2 PRIVATE leash_warnings)
target_include_directories(leash_vcan_socket PUBLIC ${LEASH_SOURCE_ROOT})

leash_add_vcan_test(test_vcan_socket SOURCES test_vcan_socket.cpp LIBRARIES leash_vcan_socket)
leash_add_vcan_test(can_utils_sanity SCRIPT can_utils_sanity.sh)
# Not CAN, but a kernel this machine's lacks as well: the teaching gamepad on a uinput device (evdev, uinput).
leash_add_vcan_test(test_evdev_uinput SOURCES test_evdev_uinput.cpp LIBRARIES leash_hal_linux PkgConfig::LIBEVDEV)

# The harness's host-side parts (modinfo, module order, ldd output, the initramfs archive, the console protocol).
add_test(NAME test_vcan_harness COMMAND /usr/bin/python3 -m unittest -v test_vcan_harness
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/vm)
set_tests_properties(test_vcan_harness PROPERTIES LABELS unit)

# hal/can against vcan0 and vcan1: the transport, every driver against the emulated devices, and the latency from
# the wire to a driver's sample (a benchmark that prints numbers; it needs SocketCAN, so it runs in the VM).
leash_add_vcan_test(test_can_transport SOURCES test_can_transport.cpp
  LIBRARIES leash_can_drivers leash_can_emulator_devices leash_vcan_socket)
leash_add_vcan_test(test_can_drivers_vcan SOURCES test_can_drivers_vcan.cpp
  LIBRARIES leash_can_drivers leash_can_emulator_devices leash_vcan_socket)
# The runtime's watchdog stopping the axes on the wire while the loop is stalled (OdriveEmergencyStop).
leash_add_vcan_test(test_emergency_stop_vcan SOURCES test_emergency_stop_vcan.cpp
  LIBRARIES leash_can_drivers leash_runtime_safety leash_vcan_socket)
leash_add_vcan_test(bench_can_latency SOURCES bench_can_latency.cpp
  LIBRARIES leash_can_drivers leash_can_emulator_devices leash_vcan_socket)
leash_add_vcan_program(leash_can_emulator)
leash_add_vcan_test(can_emulator_cli SCRIPT can_emulator_cli.sh)
leash_add_vcan_test(test_can_fixed_memory
  SOURCES test_can_fixed_memory.cpp ${LEASH_SOURCE_ROOT}/tests/support/allocation_counter.cpp
  LIBRARIES leash_can_drivers leash_can_emulator_devices)

# leash_runtime against the Bullet robot behind the CAN bridge (sim/bridge, docs/can/bridge.md, docs/runtime.md):
# taught a lap, stopped by SIGTERM (the bridge sees the axes idle at zero velocity), restarted from the saved memory
# for a second lap. One script, two tests in order.
leash_add_vcan_program(leash_sim_bridge)
leash_add_vcan_program(leash_runtime)
leash_add_vcan_test(runtime_teach SCRIPT runtime_round.sh)
leash_add_vcan_test(runtime_reproduce SCRIPT runtime_round.sh)

# The deployment of docs/deploy.md: leash_sil teaches the bridge's circuit on the host and saves the memory
# (teach_in_sil.sh, a ctest fixture the vcan boot requires); in the guest, leash_runtime loads it and drives the
# bridge round the circuit.
add_test(NAME vcan_sil_memory COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/teach_in_sil.sh $<TARGET_FILE:leash_sil>
  ${LEASH_SOURCE_ROOT}/sim/worlds/fig4.yaml ${CMAKE_BINARY_DIR}/vcan-sil)
set_tests_properties(vcan_sil_memory PROPERTIES LABELS vcan TIMEOUT 330 FIXTURES_SETUP vcan_sil_memory)
leash_add_vcan_data(sil-circuit.leash ${CMAKE_BINARY_DIR}/vcan-sil/sil-circuit.leash FIXTURE vcan_sil_memory)
leash_add_vcan_data(sil-circuit.txt ${CMAKE_BINARY_DIR}/vcan-sil/sil-circuit.txt FIXTURE vcan_sil_memory)
leash_add_vcan_test(runtime_sil_memory SCRIPT runtime_round.sh)
