# The onboard runtime (issue 6, docs/runtime.md, docs/runtime-safety.md).
find_package(Threads REQUIRED)
find_package(CLI11 REQUIRED)

# The safety: the supervisor's state table and the control loop's watchdog.
add_library(leash_runtime_safety STATIC safety_supervisor.cpp loop_watchdog.cpp)
target_include_directories(leash_runtime_safety PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_runtime_safety PUBLIC Threads::Threads PRIVATE leash_warnings)

# The log: levels, the journal under systemd (sd-journal, libsystemd-dev), plain stderr elsewhere.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBSYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
add_library(leash_runtime_log STATIC log/log_level.cpp log/logger.cpp)
target_include_directories(leash_runtime_log PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_runtime_log PRIVATE PkgConfig::LIBSYSTEMD leash_warnings)

# The config, the memory on disk, the devices' lifecycle, the loop's timer: everything but main(), for the tests.
add_library(leash_runtime_lib STATIC runtime_config.cpp memory_store.cpp device_readings.cpp robot_devices.cpp
  can_devices.cpp in_memory_devices.cpp runtime_joystick.cpp runtime_camera.cpp synthetic_camera.cpp realtime.cpp loop_timer.cpp
  signals.cpp control_cycle.cpp runtime.cpp)
target_include_directories(leash_runtime_lib PUBLIC ${LEASH_SOURCE_ROOT})
target_link_libraries(leash_runtime_lib
  PUBLIC leash_runtime_safety leash_runtime_log leash_yaml_fields leash_host_memory_file leash_can_drivers leash_hal_linux
         leash_telemetry leash_model_text leash_firmware
  PRIVATE leash_warnings)

add_executable(leash_runtime runtime_main.cpp)
target_link_libraries(leash_runtime PRIVATE leash_runtime_lib CLI11::CLI11 leash_warnings)
# The V4L2 camera module is dlopen()ed, not linked (hal/linux/v4l2_camera_module.hpp): found through the RUNPATH,
# in the build folder and, installed, in ../lib/leash beside bin/.
add_dependencies(leash_runtime leash_v4l2_camera)
set_target_properties(leash_runtime PROPERTIES BUILD_RPATH ${CMAKE_BINARY_DIR}/hal/linux
  INSTALL_RPATH "$ORIGIN/../lib/leash")
# The CLI11 false positive of hal/can/CMakeLists.txt (CLI::detail::split inlined into main, GCC 12 at -O2).
set_source_files_properties(runtime_main.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
# Telemetry's DDS process, which leash_runtime starts from beside itself (host/telemetry/telemetry_bridge.hpp).
add_dependencies(leash_runtime leash_telemetry_bridge)
