# The learned network on disk: atomic file writes and the save/load of firmware/memory's format.
add_library(leash_host_memory_file STATIC file_status.cpp write_file_atomically.cpp read_file.cpp)
target_link_libraries(leash_host_memory_file PUBLIC leash_firmware PRIVATE leash_warnings)
