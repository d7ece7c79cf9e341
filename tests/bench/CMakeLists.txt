find_package(CLI11 REQUIRED)
# GCC 12 at -O2 reports a "potential null pointer dereference" inside CLI11's option-name splitting (the false
# positive of hal/can/CMakeLists.txt): off for the benches' main files, which parse their options with CLI11.
set_source_files_properties(bench_controller.cpp bench_can_codec.cpp bench_sil_speed.cpp bench_telemetry.cpp
  PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)

add_executable(bench_controller bench_controller.cpp)
target_link_libraries(bench_controller PRIVATE leash_firmware CLI11::CLI11 leash_warnings)
target_include_directories(bench_controller PRIVATE ${LEASH_SOURCE_ROOT})
# A short run under ctest, label bench: it must run and print, its numbers are read, not asserted.
add_test(NAME bench_controller COMMAND bench_controller --iterations 4000)
set_tests_properties(bench_controller PROPERTIES LABELS bench)

# The CAN codec's cost per frame, and the bus load the DBC's rates put on a 1 Mbit/s bus (host/tools/can_bus_load.py
# with the venv's cantools). Label bench: numbers to read, nothing asserted about time.
add_executable(bench_can_codec bench_can_codec.cpp)
target_link_libraries(bench_can_codec PRIVATE leash_can_codec CLI11::CLI11 leash_warnings)
target_include_directories(bench_can_codec PRIVATE ${LEASH_SOURCE_ROOT})
add_test(NAME bench_can_codec COMMAND bench_can_codec --batches 300)
set_tests_properties(bench_can_codec PROPERTIES LABELS bench)
add_test(NAME bench_can_bus_load
  COMMAND ${LEASH_VENV_PYTHON} ${LEASH_SOURCE_ROOT}/host/tools/can_bus_load.py ${LEASH_SOURCE_ROOT}/docs/can/leash.dbc)
set_tests_properties(bench_can_bus_load PROPERTIES LABELS bench)

# The whole pick-and-place run on the Bullet platform, camera included: simulated seconds per wall second.
add_executable(bench_sil_speed bench_sil_speed.cpp)
target_link_libraries(bench_sil_speed PRIVATE leash_sim_runner leash_sim_world CLI11::CLI11 leash_warnings)
target_include_directories(bench_sil_speed PRIVATE ${LEASH_SOURCE_ROOT})
target_compile_definitions(bench_sil_speed PRIVATE LEASH_DEFAULT_WORLD="${LEASH_SOURCE_ROOT}/sim/worlds/fig4.yaml")
add_test(NAME bench_sil_speed COMMAND bench_sil_speed --rounds 6)
set_tests_properties(bench_sil_speed PROPERTIES LABELS bench)

# The telemetry over Cyclone DDS on loopback: publish cost, end-to-end latency, samples per second, drops at 20 Hz.
add_executable(bench_telemetry bench_telemetry.cpp)
target_link_libraries(bench_telemetry PRIVATE leash_telemetry CLI11::CLI11 leash_warnings)
target_compile_definitions(bench_telemetry PRIVATE LEASH_TELEMETRY_BRIDGE="$<TARGET_FILE:leash_telemetry_bridge>")
add_dependencies(bench_telemetry leash_telemetry_bridge)
target_include_directories(bench_telemetry PRIVATE ${LEASH_SOURCE_ROOT})
add_test(NAME bench_telemetry COMMAND bench_telemetry --dds-config ${LEASH_SOURCE_ROOT}/host/telemetry/cyclonedds-loopback.xml
  --domain-id 125 --seconds-at-20hz 5)
set_tests_properties(bench_telemetry PROPERTIES LABELS bench TIMEOUT 120)

# leash_runtime's control-loop period jitter over 60 s at 20 Hz with telemetry on (in-memory devices): printed.
add_test(NAME bench_runtime_jitter COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_runtime_jitter.sh
  $<TARGET_FILE:leash_runtime> ${LEASH_SOURCE_ROOT}/host/telemetry/cyclonedds-loopback.xml 60 50)
set_tests_properties(bench_runtime_jitter PROPERTIES LABELS bench TIMEOUT 150)
