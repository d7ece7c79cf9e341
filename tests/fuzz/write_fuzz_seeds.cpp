// Writes the fuzz targets' seed corpora, made by the codecs' own encoders so they follow the code:
//   <folder>/can/      every CAN message's typical frame (tests/support/can_messages.hpp), at the default node ids
//                      and at node 63, in the input layout of fuzz_frame_input.hpp; every decoder target reads them
//                      all, so it starts from its own valid frames and from its neighbours'
//   <folder>/network/  the reference network's file, as versions 1 and 2 too, and an empty network's
//                      (network_file_reference.hpp)
// Usage: write_fuzz_seeds <folder>. Exit status 1 when a seed does not encode or cannot be written.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <tuple>

#include <CLI/CLI.hpp>

#include "hal/can/codec/node_ids.hpp"
#include "tests/fuzz/fuzz_frame_input.hpp"
#include "tests/fuzz/network_file_reference.hpp"
#include "tests/support/older_network_file.hpp"
#include "tests/support/can_messages.hpp"

namespace {

namespace fs = std::filesystem;
namespace can = leash::hal::can;

bool write_file(const fs::path& path, std::span<const std::uint8_t> bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) std::fprintf(stderr, "write_fuzz_seeds: cannot write %s\n", path.c_str());
  return static_cast<bool>(out);
}

template <typename Message>
bool write_can_seeds(const fs::path& folder) {
  const can::CanNodeIds ids;
  const std::uint8_t default_node = leash::test::node_of<Message>(ids);
  const std::string protocol = leash::test::kIsOdrive<Message> ? "odrive" : "io_node";
  bool ok = true;
  for (const std::uint8_t node : {default_node, can::kMaxNodeId}) {
    const can::Encoded encoded = encode(node, leash::test::sample<Message>());
    if (!encoded.ok()) {
      std::fprintf(stderr, "write_fuzz_seeds: the sample %s does not encode\n", Message::kLayout.name.data());
      return false;
    }
    const auto bytes = leash::fuzz::write_frame_input({node, encoded.frame});
    const std::string name = protocol + "_" + std::string(Message::kLayout.name) + "_node" + std::to_string(node);
    ok = write_file(folder / name, bytes) && ok;
  }
  return ok;
}

template <typename... Messages>
bool write_all_can_seeds(const fs::path& folder, std::tuple<Messages...> /*types*/) {
  return (write_can_seeds<Messages>(folder) && ...);
}

bool write_network_seeds(const fs::path& folder) {
  const std::vector<std::uint8_t> reference = leash::fuzz::file_of(leash::fuzz::reference_network());
  const std::vector<std::uint8_t> empty = leash::fuzz::file_of(leash::fuzz::FuzzNetwork{});
  if (reference.empty() || empty.empty()) {
    std::fprintf(stderr, "write_fuzz_seeds: the reference or the empty network does not encode\n");
    return false;
  }
  return write_file(folder / "reference", reference) && write_file(folder / "empty", empty) &&
         write_file(folder / "reference-v1", leash::test::older_network_file(reference, 1)) &&
         write_file(folder / "reference-v2", leash::test::older_network_file(reference, 2));
}

}  // namespace

int main(int argc, char** argv) {
  std::string folder;
  CLI::App app{"writes the fuzzers' seed corpora: every CAN message and reference network files"};
  app.add_option("folder", folder, "where the can/ and network/ corpora go")->required();
  CLI11_PARSE(app, argc, argv);
  const fs::path root = folder;
  for (const char* corpus : {"can", "network"}) {
    std::error_code error;
    fs::create_directories(root / corpus, error);
    if (error) {
      std::fprintf(stderr, "write_fuzz_seeds: cannot create %s: %s\n", (root / corpus).c_str(), error.message().c_str());
      return 1;
    }
  }
  const bool ok = write_all_can_seeds(root / "can", leash::test::OdriveMessages{}) &&
                  write_all_can_seeds(root / "can", leash::test::IoNodeMessages{}) &&
                  write_network_seeds(root / "network");
  return ok ? 0 : 1;
}
