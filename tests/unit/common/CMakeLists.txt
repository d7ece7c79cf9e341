leash_add_test(test_common LABEL unit SOURCES test_angles.cpp LIBRARIES leash_firmware)
