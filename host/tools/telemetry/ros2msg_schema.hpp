#pragma once
// The ROS 2 message schemas of leash's topics, as an MCAP file carries them (encoding "ros2msg"): the type's .msg
// text, then every message type it uses, directly or through another, each after a line of 80 '=' and
// "MSG: pkg/Name", the layout rosbag2 writes and ROS 2 readers parse. The .msg texts are those of
// host/telemetry/msg/<package>/<Name>.msg, built into the program (ros2msg_definitions.hpp).

#include <string>
#include <string_view>

namespace leash::telemetry {

/// The ROS 2 name of a type from its DDS name (rosidl's wire mapping): "leash_msgs::msg::dds_::ModelState_" ->
/// "leash_msgs/msg/ModelState". Throws std::invalid_argument for a name not of that form.
std::string ros2_type_name(std::string_view dds_type_name);

/// The ros2msg schema of `ros2_type` ("pkg/msg/Name" or "pkg/Name"). Throws std::invalid_argument naming the type
/// when it, or a type it uses, has no .msg file.
std::string ros2msg_schema(std::string_view ros2_type);

}  // namespace leash::telemetry
