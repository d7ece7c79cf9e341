#pragma once
// The learned network on disk: firmware/memory's codec (docs/memory-format.md) on top of an atomic file write.
// A save never leaves a broken file, a load never leaves a half-loaded network.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "firmware/memory/network_codec.hpp"
#include "firmware/model/network.hpp"
#include "host/memory_file/file_status.hpp"
#include "host/memory_file/read_file.hpp"
#include "host/memory_file/write_file_atomically.hpp"

namespace leash {

/// Writes `network` to `path` atomically. A network that would not load back (a NaN orientation, say) is refused
/// as FileError::rejected, and the file keeps its last good content.
template <class Capacity>
[[nodiscard]] FileStatus save_network(const std::filesystem::path& path, const Network<Capacity>& network) {
  std::vector<std::uint8_t> bytes(encoded_size(network));
  const EncodeResult encoded = encode(network, bytes);
  if (!encoded.ok()) {
    return {FileError::rejected, "save network to " + path.string() + ": " + to_string(encoded.status)};
  }
  return write_file_atomically(path, bytes);
}

/// Replaces `network` with the one saved at `path`. On any error (not_found, too_big, io, or rejected by the
/// codec) the network is left exactly as it was, and the message names the path and the reason. A file larger
/// than any network of this build can be is refused before it is read.
template <class Capacity>
[[nodiscard]] FileStatus load_network(const std::filesystem::path& path, Network<Capacity>& network) {
  FileBytes file = read_file(path, max_encoded_size<Capacity>);
  if (!file.status.ok()) {
    file.status.message = "load network: " + file.status.message;
    return file.status;
  }
  const DecodeStatus decoded = decode(std::span<const std::uint8_t>(file.bytes), network);
  if (decoded != DecodeStatus::ok) {
    return {FileError::rejected, "load network from " + path.string() + ": " + to_string(decoded)};
  }
  return {};
}

}  // namespace leash
