# unit tests, one folder per module
add_subdirectory(common)
add_subdirectory(model)
add_subdirectory(vision)
add_subdirectory(hal)
add_subdirectory(control)
add_subdirectory(memory)
add_subdirectory(architecture)
