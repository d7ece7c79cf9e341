leash_add_test(test_memory LABEL unit
  SOURCES test_crc32.cpp test_network_round_trip.cpp test_network_rejects.cpp
  LIBRARIES leash_firmware)
leash_add_test(test_memory_file LABEL unit
  SOURCES test_file_io.cpp test_network_file.cpp test_save_killed.cpp
  LIBRARIES leash_host_memory_file)
