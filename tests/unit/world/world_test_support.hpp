#pragma once
// Shared by the world tests: a small valid world to build cases on, and writing the files they read back.

#include <filesystem>
#include <fstream>
#include <string>

namespace leash::test {

/// A room 6 m x 5 m with 1.5 m walls and a start at (3, 2.5) facing north: lines 1-3, so that a case appended to
/// it starts at line 4.
inline const std::string kSmallRoomHead =
    "version: 1\n"
    "room: {width_m: 6, depth_m: 5, wall_height_m: 1.5}\n"
    "robot_start: {x_m: 3, y_m: 2.5, heading_deg: 90}\n";

inline void write_file(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream file(path, std::ios::binary);
  file << bytes;
}

}  // namespace leash::test
