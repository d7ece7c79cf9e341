#pragma once
// ODrive's CAN Simple messages that leash uses, laid out exactly as ODrive's own DBC (firmware 0.5,
// odrive-cansimple.dbc) lays them out, and as docs/can/leash.dbc repeats them per axis. The ranges of the
// enumerated signals are leash's additions; they change no decoded value.

#include <array>
#include <cstdint>

#include "hal/can/codec/signal_layout.hpp"

namespace leash::hal::can::odrive {

inline constexpr std::int64_t kU32Max = 0xFFFFFFFF;

namespace signals {
inline constexpr SignalLayout kAxisError{.name = "Axis_Error", .start_bit = 0, .length_bits = 32,
                                         .raw_maximum = kU32Max};
inline constexpr SignalLayout kAxisState{.name = "Axis_State", .start_bit = 32, .length_bits = 32,
                                         .raw_maximum = kU32Max};
inline constexpr SignalLayout kAxisRequestedState{.name = "Axis_Requested_State", .start_bit = 0, .length_bits = 32,
                                                  .raw_maximum = 13};
inline constexpr SignalLayout kPosEstimate{.name = "Pos_Estimate", .start_bit = 0, .length_bits = 32,
                                           .type = SignalType::float32};
inline constexpr SignalLayout kVelEstimate{.name = "Vel_Estimate", .start_bit = 32, .length_bits = 32,
                                           .type = SignalType::float32};
inline constexpr SignalLayout kControlMode{.name = "Control_Mode", .start_bit = 0, .length_bits = 32, .raw_maximum = 3};
inline constexpr SignalLayout kInputMode{.name = "Input_Mode", .start_bit = 32, .length_bits = 32, .raw_maximum = 8};
inline constexpr SignalLayout kInputVel{.name = "Input_Vel", .start_bit = 0, .length_bits = 32,
                                        .type = SignalType::float32};
inline constexpr SignalLayout kInputTorqueFf{.name = "Input_Torque_FF", .start_bit = 32, .length_bits = 32,
                                             .type = SignalType::float32};

inline constexpr std::array kHeartbeat{kAxisError, kAxisState};
inline constexpr std::array kSetAxisState{kAxisRequestedState};
inline constexpr std::array kEncoderEstimates{kPosEstimate, kVelEstimate};
inline constexpr std::array kSetControllerMode{kControlMode, kInputMode};
inline constexpr std::array kSetInputVel{kInputVel, kInputTorqueFf};
}  // namespace signals

/// Cycle times are the ODrive's configuration (axis.config.can.heartbeat_rate_ms, encoder_rate_ms) and leash's
/// control step for the velocity set point; docs/can/protocol.md lists them.
namespace layouts {
inline constexpr MessageLayout kHeartbeat{"Heartbeat", 0x01, 8, 100, signals::kHeartbeat};
inline constexpr MessageLayout kEstop{"Estop", 0x02, 0, 0, {}};
inline constexpr MessageLayout kSetAxisState{"Set_Axis_State", 0x07, 8, 0, signals::kSetAxisState};
inline constexpr MessageLayout kEncoderEstimates{"Get_Encoder_Estimates", 0x09, 8, 10, signals::kEncoderEstimates};
inline constexpr MessageLayout kSetControllerMode{"Set_Controller_Mode", 0x0B, 8, 0, signals::kSetControllerMode};
inline constexpr MessageLayout kSetInputVel{"Set_Input_Vel", 0x0D, 8, 50, signals::kSetInputVel};
inline constexpr MessageLayout kClearErrors{"Clear_Errors", 0x18, 0, 0, {}};

inline constexpr std::array kAll{&kHeartbeat, &kEstop, &kSetAxisState, &kEncoderEstimates, &kSetControllerMode,
                                 &kSetInputVel, &kClearErrors};
}  // namespace layouts

}  // namespace leash::hal::can::odrive
