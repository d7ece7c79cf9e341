# libFuzzer targets (docs/can/fuzzing.md): one binary per CAN decoder, one for the network file decoder, and the
# seed corpus writer. Built only in the clang "fuzz" preset (LEASH_BUILD_FUZZERS), which compiles everything with
# -fsanitize=fuzzer-no-link,address,undefined; run with tests/fuzz/run_fuzz.sh, ctest test "fuzz" in the release
# build.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "LEASH_BUILD_FUZZERS needs clang (libFuzzer): use `cmake --preset fuzz`")
endif()

add_custom_target(leash_fuzzers)

# Lines of "<target> <binary> <seed corpus folder name> <max input bytes>" for run_fuzz.sh, so the list of targets
# lives only here.
set(leash_fuzz_manifest "")

# leash_add_fuzzer(<target> SEEDS <corpus> MAX_LEN <bytes> SOURCES <files...> [DEFINITIONS <defs...>]
#                  [LIBRARIES <targets...>])
# SEEDS names a folder write_fuzz_seeds writes; MAX_LEN is libFuzzer's -max_len, the longest input it tries.
function(leash_add_fuzzer name)
  cmake_parse_arguments(ARG "" "SEEDS;MAX_LEN" "SOURCES;DEFINITIONS;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_definitions(${name} PRIVATE ${ARG_DEFINITIONS})
  target_include_directories(${name} PRIVATE ${LEASH_SOURCE_ROOT})
  target_link_libraries(${name} PRIVATE leash_warnings ${ARG_LIBRARIES})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(leash_fuzzers ${name})
  set(leash_fuzz_manifest "${leash_fuzz_manifest}${name} $<TARGET_FILE:${name}> ${ARG_SEEDS} ${ARG_MAX_LEN}\n" PARENT_SCOPE)
endfunction()

# Every decoder of hal/can/codec: the target's name, then the message type (namespaces odrive and io_node).
set(leash_can_decoders
  odrive_heartbeat=odrive::Heartbeat
  odrive_estop=odrive::Estop
  odrive_set_axis_state=odrive::SetAxisState
  odrive_encoder_estimates=odrive::EncoderEstimates
  odrive_set_controller_mode=odrive::SetControllerMode
  odrive_set_input_vel=odrive::SetInputVel
  odrive_clear_errors=odrive::ClearErrors
  io_node_heartbeat=io_node::Heartbeat
  io_node_pan_command=io_node::PanCommand
  io_node_gripper_command=io_node::GripperCommand
  io_node_pan_status=io_node::PanStatus
  io_node_compass=io_node::Compass
  io_node_ultrasonic=io_node::Ultrasonic
  io_node_gripper_status=io_node::GripperStatus
  io_node_joystick=io_node::Joystick)
foreach(decoder IN LISTS leash_can_decoders)
  string(REGEX MATCH "^([a-z_]+)=(.+)$" matched "${decoder}")
  # Input bytes past the 14 of fuzz_frame_input.hpp are ignored, so longer inputs would only waste executions.
  leash_add_fuzzer(fuzz_can_${CMAKE_MATCH_1} SEEDS can MAX_LEN 14
    SOURCES fuzz_can_decoder.cpp
    DEFINITIONS LEASH_FUZZ_MESSAGE=${CMAKE_MATCH_2}
    LIBRARIES leash_can_codec)
endforeach()

# 8 KB: room for the reference file (3.3 KB) to grow by a few prototypes of 1 KB each.
leash_add_fuzzer(fuzz_network_file SEEDS network MAX_LEN 8192 SOURCES fuzz_network_file.cpp LIBRARIES leash_firmware)

add_executable(write_fuzz_seeds write_fuzz_seeds.cpp)
target_include_directories(write_fuzz_seeds PRIVATE ${LEASH_SOURCE_ROOT})
find_package(CLI11 REQUIRED)
target_link_libraries(write_fuzz_seeds PRIVATE leash_warnings leash_can_codec leash_firmware CLI11::CLI11)
# The CLI11 false positive of hal/can/CMakeLists.txt (GCC 12 at -O2).
set_source_files_properties(write_fuzz_seeds.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
add_dependencies(leash_fuzzers write_fuzz_seeds)

file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/fuzz_targets.txt CONTENT "${leash_fuzz_manifest}")
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/write_fuzz_seeds.txt CONTENT "$<TARGET_FILE:write_fuzz_seeds>\n")
