#pragma once
// The plain sample every sensor delivers: a value, the time it was measured, and whether it can be trusted.
// Shared by hal/ (which fills samples) and the controller (which refuses to act on untrustworthy ones).

#include <cstdint>

namespace leash {

enum class SampleStatus : std::uint8_t {
  ok,            ///< a fresh, in-range measurement
  stale,         ///< no data yet, or the last data is older than the device's timeout
  out_of_range,  ///< the device answered, but the value is outside its physical range (or not finite)
  fault,         ///< the device reports an error
};

const char* to_string(SampleStatus status);

template <typename Value>
struct Sample {
  Value value{};
  double stamp_s = 0.0;  ///< when the value was measured, on the clock the snapshot's time_s uses
  SampleStatus status = SampleStatus::stale;

  bool ok() const { return status == SampleStatus::ok; }
};

}  // namespace leash
