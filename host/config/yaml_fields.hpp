#pragma once
// Strict reading of a YAML document for file formats that must reject what they do not understand: every key
// known, no key twice, every value of the expected type, numbers parsed the same in every locale. A problem
// throws FieldError naming the value's path and line; the format's loader catches it at its boundary and turns
// it into its own error result.

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace leash::config {

/// What went wrong, and where. Thrown by the readers below.
struct FieldError {
  int line = 0;        ///< 1-based; 0 when unknown
  std::string field;   ///< "blocks[2].colour"
  std::string message;
};

/// A value of the document and where it came from.
struct Field {
  YAML::Node node;
  std::string path;  ///< "room.width_m", "blocks[2]"; empty for the document itself
  int line = 0;      ///< 1-based: the line of its key, or of the value itself in a sequence
};

/// The single YAML document of `text`. Throws FieldError (without a field) when the text holds no document or
/// more than one, and YAML::Exception on a syntax error. Use it instead of YAML::LoadAll, which in yaml-cpp 0.7
/// never returns on some malformed input (a stray ',', jbeder/yaml-cpp#1040) and allocates until memory runs out.
YAML::Node load_single_document(const std::string& text);

/// The 1-based line of a node, or `fallback` when yaml-cpp has no position for it (an empty value).
int line_of(const YAML::Node& node, int fallback);

[[noreturn]] void reject(const Field& field, const std::string& message);

/// A mapping whose keys were all found in the format's list of known keys, each at most once.
class Mapping {
 public:
  Mapping(const Field& field, std::initializer_list<std::string_view> known_keys);

  /// The value of `key`; throws "missing required key" at the mapping's line when it is absent.
  Field required(std::string_view key) const;
  std::optional<Field> optional(std::string_view key) const;

 private:
  struct Entry {
    std::string key;
    Field value;
  };
  Field field_;
  std::vector<Entry> entries_;
};

/// A finite decimal number ("1.5", "-2", "3e-1"). Rejects quoted strings, .inf and .nan.
float read_number(const Field& field);

/// A decimal integer within [low, high].
std::int64_t read_integer(const Field& field, std::int64_t low, std::int64_t high);

/// A decimal integer within [0, 2^64).
std::uint64_t read_unsigned(const Field& field);

/// `true` or `false`, unquoted (YAML 1.2's spellings only: "yes", "on" and "1" are refused).
bool read_bool(const Field& field);

/// A non-empty scalar, as written.
std::string read_text(const Field& field);

/// The elements of a sequence, as fields "<path>[i]". An absent or empty value counts as an empty sequence.
std::vector<Field> read_sequence(const Field& field);

/// `value` parsed as a decimal integer if it is a plain scalar that is one; nullopt otherwise. For formats that
/// report a compound value (a colour) as a whole.
std::optional<std::int64_t> plain_integer(const YAML::Node& value);

/// Shortest text that reads back as `value`: "6", "0.15", "-2.5".
std::string number_text(float value);

}  // namespace leash::config
