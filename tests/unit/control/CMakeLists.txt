leash_add_test(test_control LABEL unit
  SOURCES test_controller.cpp test_heading_estimator.cpp test_model_switches.cpp test_navigator_load.cpp
          test_navigator_turn_around.cpp
  LIBRARIES leash_firmware leash_model_text)

# Its own binary: it interposes the allocator, and compiles Eigen with run-time malloc checks armed
# (EIGEN_RUNTIME_NO_MALLOC, assertions on even in release builds).
leash_add_test(test_fixed_memory LABEL unit
  SOURCES test_fixed_memory.cpp ${LEASH_SOURCE_ROOT}/tests/support/allocation_counter.cpp
  LIBRARIES leash_firmware)
target_compile_definitions(test_fixed_memory PRIVATE EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(test_fixed_memory PRIVATE -UNDEBUG)
