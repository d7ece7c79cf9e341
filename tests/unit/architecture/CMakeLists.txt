leash_add_test(test_architecture LABEL unit SOURCES test_firmware_dependency_rule.cpp)
target_compile_definitions(test_architecture PRIVATE LEASH_FIRMWARE_DIR="${LEASH_SOURCE_ROOT}/firmware")
