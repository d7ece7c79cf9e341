#include "hal/can/codec/codec_result.hpp"

namespace leash::hal::can {

const char* to_string(CodecError error) noexcept {
  switch (error) {
    case CodecError::none: return "none";
    case CodecError::invalid_node_id: return "invalid_node_id";
    case CodecError::wrong_id: return "wrong_id";
    case CodecError::wrong_length: return "wrong_length";
    case CodecError::out_of_range: return "out_of_range";
    case CodecError::not_finite: return "not_finite";
  }
  return "unknown";
}

}  // namespace leash::hal::can
