#pragma once
// The IO node's messages (leash's own protocol), as docs/can/leash.dbc declares them. Every frame is 8 bytes, with
// the device status in the low nibble of byte 6 and a rolling counter in byte 7. Resolutions: angles 0.0001 rad,
// widths 0.1 mm, ranges 1 mm, joystick axes 0.01; docs/can/protocol.md gives the reasons.

#include <array>
#include <cstdint>

#include "hal/can/codec/signal_layout.hpp"

namespace leash::hal::can::io_node {

namespace signals {
inline constexpr SignalLayout kCounter{.name = "counter", .start_bit = 56, .length_bits = 8, .raw_maximum = 255};
/// DeviceStatus, in every status frame.
inline constexpr SignalLayout kStatus{.name = "status", .start_bit = 48, .length_bits = 4, .raw_maximum = 3};

inline constexpr SignalLayout kUptime{.name = "uptime_ms", .start_bit = 0, .length_bits = 32,
                                      .raw_maximum = 0xFFFFFFFF};
inline constexpr SignalLayout kNodeState{.name = "node_state", .start_bit = 32, .length_bits = 4, .raw_maximum = 3};
inline constexpr SignalLayout kProtocolVersion{.name = "protocol_version", .start_bit = 40, .length_bits = 8,
                                               .raw_maximum = 255};

inline constexpr SignalLayout kTargetAngle{.name = "target_angle_rad", .start_bit = 0, .length_bits = 16,
                                           .type = SignalType::signed_integer, .factor = 0.0001,
                                           .raw_minimum = -31416, .raw_maximum = 31416};
inline constexpr SignalLayout kSpeedLimit{.name = "speed_limit_radps", .start_bit = 16, .length_bits = 16,
                                          .factor = 0.001, .raw_minimum = 1, .raw_maximum = 20000};

inline constexpr SignalLayout kMotion{.name = "motion", .start_bit = 0, .length_bits = 4, .raw_maximum = 1};
inline constexpr SignalLayout kTargetWidth{.name = "target_width_m", .start_bit = 8, .length_bits = 16,
                                           .factor = 0.0001, .raw_maximum = 2500};

inline constexpr SignalLayout kAngle{.name = "angle_rad", .start_bit = 0, .length_bits = 16,
                                     .type = SignalType::signed_integer, .factor = 0.0001,
                                     .raw_minimum = -31416, .raw_maximum = 31416};
inline constexpr SignalLayout kMoving{.name = "moving", .start_bit = 16, .length_bits = 1, .raw_maximum = 1};

/// [0, 2 pi): 62831 steps of 0.0001 rad; 62832 would be 2 pi, which is heading 0.
inline constexpr SignalLayout kHeading{.name = "heading_rad", .start_bit = 0, .length_bits = 16, .factor = 0.0001,
                                       .raw_maximum = 62831};

inline constexpr SignalLayout kRange{.name = "range_m", .start_bit = 0, .length_bits = 16, .factor = 0.001,
                                     .raw_maximum = 10000};

inline constexpr SignalLayout kWidth{.name = "width_m", .start_bit = 0, .length_bits = 16, .factor = 0.0001,
                                     .raw_maximum = 2500};
inline constexpr SignalLayout kWidthState{.name = "width_state", .start_bit = 16, .length_bits = 4, .raw_maximum = 2};

inline constexpr std::array kJoystickAxes{
    SignalLayout{.name = "axis_0", .start_bit = 0, .length_bits = 8, .type = SignalType::signed_integer,
                 .factor = 0.01, .raw_minimum = -100, .raw_maximum = 100},
    SignalLayout{.name = "axis_1", .start_bit = 8, .length_bits = 8, .type = SignalType::signed_integer,
                 .factor = 0.01, .raw_minimum = -100, .raw_maximum = 100},
    SignalLayout{.name = "axis_2", .start_bit = 16, .length_bits = 8, .type = SignalType::signed_integer,
                 .factor = 0.01, .raw_minimum = -100, .raw_maximum = 100},
    SignalLayout{.name = "axis_3", .start_bit = 24, .length_bits = 8, .type = SignalType::signed_integer,
                 .factor = 0.01, .raw_minimum = -100, .raw_maximum = 100},
};
inline constexpr SignalLayout kButtons{.name = "buttons", .start_bit = 32, .length_bits = 16, .raw_maximum = 0xFFFF};
inline constexpr SignalLayout kConnected{.name = "connected", .start_bit = 52, .length_bits = 1, .raw_maximum = 1};

inline constexpr std::array kHeartbeat{kUptime, kNodeState, kProtocolVersion, kCounter};
inline constexpr std::array kPanCommand{kTargetAngle, kSpeedLimit, kCounter};
inline constexpr std::array kGripperCommand{kMotion, kTargetWidth, kCounter};
inline constexpr std::array kPanStatus{kAngle, kMoving, kStatus, kCounter};
inline constexpr std::array kCompass{kHeading, kStatus, kCounter};
inline constexpr std::array kUltrasonic{kRange, kStatus, kCounter};
inline constexpr std::array kGripperStatus{kWidth, kWidthState, kStatus, kCounter};
inline constexpr std::array kJoystick{kJoystickAxes[0], kJoystickAxes[1], kJoystickAxes[2], kJoystickAxes[3],
                                      kButtons,         kStatus,          kConnected,       kCounter};
}  // namespace signals

/// A lower id wins arbitration: the heartbeat and leash's commands go before the status frames.
namespace layouts {
inline constexpr MessageLayout kHeartbeat{"Io_Heartbeat", 0x01, 8, 100, signals::kHeartbeat};
inline constexpr MessageLayout kPanCommand{"Pan_Command", 0x02, 8, 50, signals::kPanCommand};
inline constexpr MessageLayout kGripperCommand{"Gripper_Command", 0x03, 8, 0, signals::kGripperCommand};
inline constexpr MessageLayout kPanStatus{"Pan_Status", 0x04, 8, 20, signals::kPanStatus};
inline constexpr MessageLayout kCompass{"Compass", 0x05, 8, 20, signals::kCompass};
inline constexpr MessageLayout kUltrasonic{"Ultrasonic", 0x06, 8, 50, signals::kUltrasonic};
inline constexpr MessageLayout kGripperStatus{"Gripper_Status", 0x07, 8, 100, signals::kGripperStatus};
inline constexpr MessageLayout kJoystick{"Joystick", 0x08, 8, 20, signals::kJoystick};

inline constexpr std::array kAll{&kHeartbeat, &kPanCommand, &kGripperCommand, &kPanStatus,
                                 &kCompass,   &kUltrasonic, &kGripperStatus,  &kJoystick};
}  // namespace layouts

}  // namespace leash::hal::can::io_node
