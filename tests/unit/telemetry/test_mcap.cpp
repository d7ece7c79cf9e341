#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/tools/telemetry/mcap_writer.hpp"
#include "host/tools/telemetry/ros2msg_schema.hpp"

using namespace leash::telemetry;

namespace {

const std::string kSeparator = std::string(80, '=') + "\n";

std::vector<unsigned char> file_bytes(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("A DDS type name becomes its ROS 2 name") {
  CHECK(ros2_type_name("leash_msgs::msg::dds_::ModelState_") == "leash_msgs/msg/ModelState");
  CHECK(ros2_type_name("geometry_msgs::msg::dds_::Twist_") == "geometry_msgs/msg/Twist");
  CHECK_THROWS_AS(ros2_type_name("ModelState"), std::invalid_argument);
  CHECK_THROWS_AS(ros2_type_name("leash_msgs::msg::dds_::ModelState"), std::invalid_argument);
  CHECK_THROWS_AS(ros2_type_name("::msg::dds_::X_"), std::invalid_argument);
}

TEST_CASE("A ros2msg schema carries every message type it uses, each once, after its own text") {
  const std::string twist = ros2msg_schema("geometry_msgs/msg/Twist");
  // Twist uses Vector3 twice; it is defined once.
  CHECK(twist.rfind("# geometry_msgs/Twist", 0) == 0);
  CHECK(twist.find(kSeparator + "MSG: geometry_msgs/Vector3\n") != std::string::npos);
  CHECK(twist.find("MSG: geometry_msgs/Vector3") == twist.rfind("MSG: geometry_msgs/Vector3"));

  // Range uses Header, which uses Time: depth first, in the order of first use.
  const std::string range = ros2msg_schema("sensor_msgs/Range");
  const std::size_t header = range.find(kSeparator + "MSG: std_msgs/Header\n");
  const std::size_t time = range.find(kSeparator + "MSG: builtin_interfaces/Time\n");
  REQUIRE(header != std::string::npos);
  REQUIRE(time != std::string::npos);
  CHECK(header < time);
  CHECK(range.find("uint8 ULTRASOUND=0") < header);  // a constant is not a type to define

  CHECK_THROWS_WITH(ros2msg_schema("leash_msgs/msg/Nothing"), Catch::Contains("leash_msgs/Nothing"));
}

TEST_CASE("An MCAP file starts and ends with the magic, and its footer points into the summary") {
  const std::string path = "test_mcap_writer_layout.mcap";
  {
    McapWriter writer(path, "ros2", "test");
    const std::uint16_t schema = writer.add_schema("std_msgs/msg/Empty", "ros2msg", "");
    const std::uint16_t channel = writer.add_channel(schema, "/a", "cdr");
    const std::uint8_t payload[] = {0, 1, 0, 0};
    writer.write_message(channel, 0, 5, 5, payload, sizeof payload);
    writer.finish();
    writer.finish();  // a second finish does nothing
    CHECK(writer.message_count() == 1);
  }
  const std::vector<unsigned char> bytes = file_bytes(path);
  const std::vector<unsigned char> magic{0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
  REQUIRE(bytes.size() > 2 * magic.size() + 29);
  CHECK(std::vector<unsigned char>(bytes.begin(), bytes.begin() + 8) == magic);
  CHECK(std::vector<unsigned char>(bytes.end() - 8, bytes.end()) == magic);
  // The footer: opcode 0x02, length 20, summary_start, summary_offset_start, summary_crc.
  const std::size_t footer = bytes.size() - 8 - 29;
  CHECK(bytes[footer] == 0x02);
  CHECK(bytes[footer + 1] == 20);
  std::uint64_t summary_start = 0;
  for (int i = 7; i >= 0; --i) summary_start = (summary_start << 8U) | bytes[footer + 9 + static_cast<std::size_t>(i)];
  REQUIRE(summary_start < footer);
  CHECK(bytes[summary_start] == 0x03);  // the summary opens with the schemas
  std::remove(path.c_str());
}

TEST_CASE("An MCAP file that cannot be made is an error naming it") {
  CHECK_THROWS_WITH(McapWriter("/nonexistent-folder/x.mcap", "ros2", "test"), Catch::Contains("/nonexistent-folder/x.mcap"));
}
