leash_add_test(test_safety_supervisor LABEL unit SOURCES test_safety_supervisor.cpp LIBRARIES leash_runtime_safety)
leash_add_test(test_loop_watchdog LABEL unit SOURCES test_loop_watchdog.cpp LIBRARIES leash_runtime_safety)

# leash_runtime (docs/runtime.md): its config, its memory on disk, and the program itself as a subprocess.
leash_add_test(test_runtime_config LABEL unit SOURCES test_runtime_config.cpp LIBRARIES leash_runtime_lib)
target_compile_definitions(test_runtime_config
  PRIVATE LEASH_DEFAULT_CONFIG="${LEASH_SOURCE_ROOT}/host/runtime/config/robot.yaml")
leash_add_test(test_memory_store LABEL unit SOURCES test_memory_store.cpp LIBRARIES leash_runtime_lib)
leash_add_test(test_runtime_process LABEL unit SOURCES test_runtime_process.cpp LIBRARIES leash_runtime_lib)
target_compile_definitions(test_runtime_process PRIVATE LEASH_RUNTIME_EXE="$<TARGET_FILE:leash_runtime>")
add_dependencies(test_runtime_process leash_runtime)
leash_add_test(test_loop_timer LABEL unit SOURCES test_loop_timer.cpp LIBRARIES leash_runtime_lib)
# The control step on fake devices: the firmware's safety verdict is the one judge of the sensors.
leash_add_test(test_control_cycle LABEL unit SOURCES test_control_cycle.cpp LIBRARIES leash_runtime_lib)
# The log's level filtering, its stderr lines and the choice of the journal.
leash_add_test(test_runtime_log LABEL unit SOURCES test_runtime_log.cpp LIBRARIES leash_runtime_log)
