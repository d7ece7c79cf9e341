#include "firmware/io/sample.hpp"

namespace leash {

const char* to_string(SampleStatus status) {
  switch (status) {
    case SampleStatus::ok: return "ok";
    case SampleStatus::stale: return "stale";
    case SampleStatus::out_of_range: return "out_of_range";
    case SampleStatus::fault: return "fault";
  }
  return "unknown";
}

}  // namespace leash
