leash_add_test(test_architecture LABEL unit SOURCES test_firmware_dependency_rule.cpp)
target_compile_definitions(test_architecture PRIVATE LEASH_FIRMWARE_DIR="${LEASH_SOURCE_ROOT}/firmware")
# Every document the repository cites is in it, none beside it but the optional ODrive DBC (test_citations.py).
add_test(NAME test_citations COMMAND /usr/bin/python3 -m unittest -v test_citations
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(test_citations PROPERTIES LABELS unit
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;LEASH_SOURCE_ROOT=${LEASH_SOURCE_ROOT}")
