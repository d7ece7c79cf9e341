# Linux programs and host-side libraries
add_subdirectory(config)
add_subdirectory(memory_file)
add_subdirectory(runtime)
add_subdirectory(telemetry)
add_subdirectory(tools/telemetry)
