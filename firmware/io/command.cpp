#include "firmware/io/command.hpp"

namespace leash {

const char* to_string(SafetyStop stop) {
  switch (stop) {
    case SafetyStop::none: return "none";
    case SafetyStop::compass: return "compass";
    case SafetyStop::ultrasonic: return "ultrasonic";
    case SafetyStop::wheels: return "wheels";
    case SafetyStop::pan_servo: return "pan_servo";
    case SafetyStop::camera: return "camera";
  }
  return "unknown";
}

}  // namespace leash
