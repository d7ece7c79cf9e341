# Linux programs and host-side libraries
add_subdirectory(config)
add_subdirectory(memory_file)
add_subdirectory(runtime)
add_subdirectory(telemetry)
add_subdirectory(tools/telemetry)
# Last: the Debian package asks which program targets exist (host/deploy/CMakeLists.txt).
add_subdirectory(deploy)
