#include "sim/world/world_writer.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "host/config/yaml_fields.hpp"

namespace leash::sim {
namespace {

using config::number_text;

/// Shortest decimal that reads back as the same float (std::to_chars): "6", "0.3", "1.234".
std::string number(float value) { return number_text(value); }

/// Radians in the description, degrees in the file: the fewest decimal places that the loader turns back into the
/// same radians, converting as sim/world/world_file.cpp does (float degrees times pi / 180 in float). Converting
/// to degrees and back rounds twice, so the nearest float in degrees may miss by an ulp where a shorter decimal
/// (-117 rather than -116.99999) does not; when none of up to 9 places hits, the nearest float in degrees.
std::string degrees(float radians) {
  const float nearest_deg = static_cast<float>(static_cast<double>(radians) * 180.0 / std::numbers::pi);
  for (int places = 0; places <= 9; ++places) {
    std::array<char, 64> text{};
    const auto written =
        std::to_chars(text.data(), text.data() + text.size(), nearest_deg, std::chars_format::fixed, places);
    float read_deg = 0.0F;
    std::from_chars(text.data(), written.ptr, read_deg);
    if (read_deg * (std::numbers::pi_v<float> / 180.0F) == radians) return std::string(text.data(), written.ptr);
  }
  return number(nearest_deg);
}

std::string integer(unsigned value) { return std::to_string(value); }

bool ascii_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool word_character(char c) { return ascii_letter(c) || (c >= '0' && c <= '9') || c == '_'; }

/// `text` as YAML reads it back: plain when it is a word of ASCII letters, digits and '_' that starts with a letter
/// and is not a YAML null, double-quoted with escapes otherwise. ASCII by hand: <cctype> follows the locale.
std::string text_value(const std::string& text) {
  const bool word =
      !text.empty() && ascii_letter(text.front()) && std::all_of(text.begin(), text.end(), word_character);
  if (word && text != "null" && text != "Null" && text != "NULL") return text;
  std::string quoted = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      quoted += '\\';
      quoted += c;
    } else if (byte < 0x20 || byte == 0x7F) {
      static constexpr char kHex[] = "0123456789abcdef";
      quoted += "\\x";
      quoted += kHex[byte >> 4U];
      quoted += kHex[byte & 0xFU];
    } else {
      quoted += c;
    }
  }
  return quoted + "\"";
}

/// Indexed by Wall's values (0..3, world_description.hpp).
constexpr std::array<const char*, 4> kWallNames = {"south", "east", "north", "west"};

const char* wall_name(Wall wall) { return kWallNames[static_cast<std::size_t>(wall)]; }

void write_comment(std::ostringstream& out, const std::string& comment) {
  if (comment.empty()) return;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << (line.empty() ? "#" : "# " + line) << '\n';
}

void write_picture(std::ostringstream& out, const WallPicture& picture) {
  out << "  - {wall: " << wall_name(picture.wall) << ", along_m: " << number(picture.along_m)
      << ", width_m: " << number(picture.width_m) << ", bottom_m: " << number(picture.bottom_m)
      << ", height_m: " << number(picture.height_m) << ", ";
  if (picture.image_file.empty()) {
    out << "seed: " << std::to_string(picture.seed) << "}\n";
  } else {
    out << "image_file: " << text_value(picture.image_file) << "}\n";
  }
}

void write_block(std::ostringstream& out, const Block& block) {
  out << "  - {name: " << text_value(block.name) << ", colour: [" << integer(block.colour.red) << ", "
      << integer(block.colour.green) << ", " << integer(block.colour.blue) << "], x_m: " << number(block.x_m)
      << ", y_m: " << number(block.y_m) << ", size_x_m: " << number(block.size_x_m)
      << ", size_y_m: " << number(block.size_y_m) << ", height_m: " << number(block.height_m)
      << ", yaw_deg: " << degrees(block.yaw_rad);
  if (block.occasional()) out << ", presence: " << number(block.presence);
  out << "}\n";
}

void write_route(std::ostringstream& out, const TeachingRoute& route) {
  out << "  - {from: " << text_value(route.from) << ", to: " << text_value(route.to) << ", via: [";
  for (std::size_t index = 0; index < route.via.size(); ++index) {
    out << (index == 0 ? "" : ", ") << "{x_m: " << number(route.via[index].x_m)
        << ", y_m: " << number(route.via[index].y_m) << "}";
  }
  out << "]}\n";
}

}  // namespace

std::string world_file_text(const WorldDescription& world, const std::string& comment) {
  std::ostringstream out;
  write_comment(out, comment);
  out << "version: 1\n\n"
      << "room:\n"
      << "  width_m: " << number(world.room_width_m) << '\n'
      << "  depth_m: " << number(world.room_depth_m) << '\n'
      << "  wall_height_m: " << number(world.wall_height_m) << '\n'
      << "  wall_gray: " << integer(world.wall_gray) << '\n'
      << "  floor_gray: " << integer(world.floor_gray) << '\n'
      << "  ceiling_gray: " << integer(world.ceiling_gray) << "\n\n"
      << "robot_start:\n"
      << "  x_m: " << number(world.start.x_m) << '\n'
      << "  y_m: " << number(world.start.y_m) << '\n'
      << "  heading_deg: " << degrees(world.start.heading_rad) << "\n\n";
  // Empty lists as [] rather than left out: the file then shows every section the format has.
  out << "pictures:" << (world.pictures.empty() ? " []\n" : "\n");
  for (const WallPicture& picture : world.pictures) write_picture(out, picture);
  out << "\nblocks:" << (world.blocks.empty() ? " []\n" : "\n");
  for (const Block& block : world.blocks) write_block(out, block);
  out << "\nroutes:" << (world.routes.empty() ? " []\n" : "\n");
  for (const TeachingRoute& route : world.routes) write_route(out, route);
  return out.str();
}

std::error_code write_world_file(const std::string& path, const WorldDescription& world, const std::string& comment) {
  const std::string text = world_file_text(world, comment);
  // C stdio rather than a stream: fopen, fwrite and fclose set errno, so the caller can say why a write failed.
  errno = 0;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return {errno, std::generic_category()};
  const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
  const int write_errno = errno;
  const bool closed = std::fclose(file) == 0;
  if (!written) return {write_errno != 0 ? write_errno : EIO, std::generic_category()};
  if (!closed) return {errno != 0 ? errno : EIO, std::generic_category()};
  return {};
}

}  // namespace leash::sim
