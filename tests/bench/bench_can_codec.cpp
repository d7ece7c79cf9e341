// Benchmark (prints numbers; asserts nothing about time): the CAN codec's cost per frame, encode and decode, for
// every message of both protocols. A sample times a batch of calls; the numbers are the median and 99th percentile
// over the samples of ns per frame.
//
//   bench_can_codec [--batches N]

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include <CLI/CLI.hpp>

#include "tests/support/can_messages.hpp"
#include "tests/support/percentiles.hpp"

namespace {

namespace can = leash::hal::can;
using Clock = std::chrono::steady_clock;

constexpr int kCallsPerBatch = 1000;

/// Read through a volatile each call, so the compiler can neither hoist nor drop the codec calls.
volatile std::uint8_t g_node_id = 0;
volatile std::uint32_t g_sink = 0;

struct Costs {
  std::vector<double> encode_ns;
  std::vector<double> decode_ns;
};

template <typename Work>
double ns_per_call(Work&& work) {
  const auto start = Clock::now();
  for (int i = 0; i < kCallsPerBatch; ++i) work();
  return std::chrono::duration<double, std::nano>(Clock::now() - start).count() / kCallsPerBatch;
}

template <typename Message>
void bench(int batches, Costs& all) {
  const Message message = leash::test::sample<Message>();
  g_node_id = leash::test::node_of<Message>(can::CanNodeIds{});
  const can::CanFrame frame = encode(g_node_id, message).frame;
  Costs costs;
  for (int batch = 0; batch < batches; ++batch) {
    costs.encode_ns.push_back(ns_per_call([&] {
      const can::Encoded encoded = encode(g_node_id, message);
      g_sink = g_sink + encoded.frame.data[0] + static_cast<std::uint32_t>(encoded.error);
    }));
    costs.decode_ns.push_back(ns_per_call([&] {
      const can::Decoded<Message> decoded = leash::test::decode<Message>(g_node_id, frame);
      g_sink = g_sink + static_cast<std::uint32_t>(decoded.error);
    }));
  }
  all.encode_ns.insert(all.encode_ns.end(), costs.encode_ns.begin(), costs.encode_ns.end());
  all.decode_ns.insert(all.decode_ns.end(), costs.decode_ns.begin(), costs.decode_ns.end());
  const auto encode = leash::test::percentiles(costs.encode_ns);
  const auto decode = leash::test::percentiles(costs.decode_ns);
  const std::string name = std::string(leash::test::kIsOdrive<Message> ? "odrive::" : "io_node::") +
                           std::string(Message::kLayout.name);
  std::printf("%-34s encode median %6.1f ns  p99 %6.1f ns   decode median %6.1f ns  p99 %6.1f ns\n", name.c_str(),
              encode.median, encode.p99, decode.median, decode.p99);
}

template <typename... Messages>
void bench_all(int batches, Costs& all, std::tuple<Messages...>* /*list*/) {
  (bench<Messages>(batches, all), ...);
}

}  // namespace

int main(int argc, char** argv) {
  int batches = 2000;
  CLI::App app{"the CAN codec's cost per frame, for every message of both protocols"};
  app.add_option("--batches", batches, "batches of calls per message and direction")->check(CLI::Range(11, 1000000));
  CLI11_PARSE(app, argc, argv);
  std::printf("CAN codec cost per frame: %d batches of %d calls per message and direction\n", batches,
              kCallsPerBatch);
  Costs all;
  bench_all(batches, all, static_cast<leash::test::OdriveMessages*>(nullptr));
  bench_all(batches, all, static_cast<leash::test::IoNodeMessages*>(nullptr));
  const auto encode = leash::test::percentiles(all.encode_ns);
  const auto decode = leash::test::percentiles(all.decode_ns);
  std::printf("%-34s encode median %6.1f ns  p99 %6.1f ns   decode median %6.1f ns  p99 %6.1f ns\n",
              "every message", encode.median, encode.p99, decode.median, decode.p99);
  return 0;
}
