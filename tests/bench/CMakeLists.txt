add_executable(bench_controller bench_controller.cpp)
target_link_libraries(bench_controller PRIVATE leash_firmware leash_warnings)
target_include_directories(bench_controller PRIVATE ${LEASH_SOURCE_ROOT})
# A short run under ctest, label bench: it must run and print, its numbers are read, not asserted.
add_test(NAME bench_controller COMMAND bench_controller --iterations 4000)
set_tests_properties(bench_controller PROPERTIES LABELS bench)
