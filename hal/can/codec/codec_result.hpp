#pragma once
// What an encoder or a decoder hands back: the frame or the message, or the reason there is none.

#include <cstdint>

#include "hal/can/codec/can_frame.hpp"

namespace leash::hal::can {

enum class CodecError : std::uint8_t {
  none,
  invalid_node_id,  ///< a node id above kMaxNodeId: its frame ids would not fit 11 bits
  wrong_id,         ///< decode: the frame is not this message of this node
  wrong_length,     ///< decode: the frame's dlc is not the message's
  out_of_range,     ///< a value outside its signal's [minimum, maximum] in the DBC, or no enumerator of its type
  not_finite,       ///< NaN or infinity: given to an encoder, or received in a float signal
};

const char* to_string(CodecError error) noexcept;

struct Encoded {
  CanFrame frame;  ///< all zero unless ok()
  CodecError error = CodecError::none;

  bool ok() const noexcept { return error == CodecError::none; }
};

template <typename Message>
struct Decoded {
  Message message{};  ///< default-constructed unless ok()
  CodecError error = CodecError::none;

  bool ok() const noexcept { return error == CodecError::none; }
};

}  // namespace leash::hal::can
