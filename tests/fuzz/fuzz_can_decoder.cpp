// One libFuzzer target per CAN decoder: tests/fuzz/CMakeLists.txt builds this file once per message type, naming
// the type in LEASH_FUZZ_MESSAGE (e.g. odrive::Heartbeat), so each decoder gets its own binary, corpus and crashes.
#include <cstddef>
#include <cstdint>
#include <span>

#include "tests/fuzz/can_decoder_check.hpp"

#ifndef LEASH_FUZZ_MESSAGE
#error "LEASH_FUZZ_MESSAGE names the message type whose decoder this target fuzzes"
#endif

namespace odrive = leash::hal::can::odrive;
namespace io_node = leash::hal::can::io_node;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  leash::fuzz::check_decoder<LEASH_FUZZ_MESSAGE>(std::span<const std::uint8_t>(data, size));
  return 0;
}
