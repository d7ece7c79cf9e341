#include "host/config/yaml_fields.hpp"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>
#include <system_error>

namespace leash::config {
namespace {

/// yaml-cpp tags a quoted scalar "!" and a plain one "?": a quoted "6" is text, not a number.
bool is_plain_scalar(const YAML::Node& value) { return value.IsScalar() && value.Tag() != "!"; }

std::string found(const YAML::Node& value) {
  if (value.IsNull()) return "an empty value";
  if (value.IsSequence()) return "a list";
  if (value.IsMap()) return "a mapping";
  return (is_plain_scalar(value) ? "'" : "the quoted string '") + value.Scalar() + "'";
}

/// YAML's spellings of infinity and not-a-number (".inf", "-.Inf", ".NaN", ...), which a file must not use here.
bool is_yaml_infinity_or_nan(std::string_view text) {
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) text.remove_prefix(1);
  std::string lower;
  for (const char character : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(character)));
  return lower == ".inf" || lower == ".nan";
}

/// std::from_chars over the whole text, which (unlike yaml-cpp's stringstream conversion) ignores the locale and
/// never reads "010" as octal. YAML allows a leading '+'; from_chars does not.
template <typename Number>
std::optional<Number> parse_whole(std::string_view text, std::errc& error) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  Number value{};
  const auto [end, parse_error] = std::from_chars(text.data(), text.data() + text.size(), value);
  error = parse_error;
  if (parse_error != std::errc{} || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

std::string joined(std::initializer_list<std::string_view> words) {
  std::string text;
  for (std::string_view word : words) text += (text.empty() ? "" : ", ") + std::string(word);
  return text;
}

/// Notes where each document starts and ignores the rest: enough to count documents without building them.
class DocumentStarts final : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> marks;

  void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

YAML::Node load_single_document(const std::string& text) {
  std::istringstream stream(text);
  YAML::Parser parser(stream);
  DocumentStarts starts;
  // Two documents are enough to know there are too many; stopping there also bounds yaml-cpp's endless loop.
  while (starts.marks.size() < 2 && parser.HandleNextDocument(starts)) {
  }
  if (starts.marks.empty()) throw FieldError{0, "", "the file holds no YAML document (is it empty?)"};
  if (starts.marks.size() > 1) {
    const YAML::Mark& second = starts.marks[1];
    // A second document starting where the first did is yaml-cpp stuck on a character it cannot place.
    if (second.pos == starts.marks[0].pos) {
      const std::size_t position = static_cast<std::size_t>(second.pos);
      const std::string character = position < text.size() ? text.substr(position, 1) : std::string();
      throw FieldError{second.line + 1, "", "unexpected '" + character + "' where a value should start"};
    }
    throw FieldError{second.line + 1, "", "expected one YAML document, found a second one here"};
  }
  return YAML::Load(text);
}

int line_of(const YAML::Node& node, int fallback) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? fallback : mark.line + 1;
}

void reject(const Field& field, const std::string& message) { throw FieldError{field.line, field.path, message}; }

Mapping::Mapping(const Field& field, std::initializer_list<std::string_view> known_keys) : field_(field) {
  if (!field.node.IsMap()) reject(field, "expected a mapping of keys, found " + found(field.node));
  for (const auto& pair : field.node) {
    const int key_line = line_of(pair.first, field.line);
    const std::string key = pair.first.IsScalar() ? pair.first.Scalar() : std::string();
    Field value{pair.second, field.path.empty() ? key : field.path + "." + key, key_line};
    if (key.empty()) reject({pair.first, field.path, key_line}, "expected a plain key, found " + found(pair.first));
    if (std::find(known_keys.begin(), known_keys.end(), key) == known_keys.end()) {
      reject(value, "unknown key; expected one of: " + joined(known_keys));
    }
    for (const Entry& earlier : entries_) {
      if (earlier.key == key) reject(value, "duplicate key (first given on line " + std::to_string(earlier.value.line) + ")");
    }
    entries_.push_back({key, value});
  }
}

Field Mapping::required(std::string_view key) const {
  if (std::optional<Field> value = optional(key)) return *value;
  const std::string path = field_.path.empty() ? std::string(key) : field_.path + "." + std::string(key);
  reject({YAML::Node(), path, field_.line}, "missing required key");
}

std::optional<Field> Mapping::optional(std::string_view key) const {
  for (const Entry& entry : entries_) {
    if (entry.key == key) return entry.value;
  }
  return std::nullopt;
}

float read_number(const Field& field) {
  if (!is_plain_scalar(field.node)) reject(field, "expected a number, found " + found(field.node));
  const std::string& text = field.node.Scalar();
  if (is_yaml_infinity_or_nan(text)) reject(field, "must be a finite number, found '" + text + "'");
  std::errc error{};
  const std::optional<float> value = parse_whole<float>(text, error);
  if (error == std::errc::result_out_of_range) reject(field, "number '" + text + "' is out of range");
  if (!value) reject(field, "expected a number, found " + found(field.node));
  if (!std::isfinite(*value)) reject(field, "must be a finite number, found '" + text + "'");
  return *value;
}

std::optional<std::int64_t> plain_integer(const YAML::Node& value) {
  if (!is_plain_scalar(value)) return std::nullopt;
  std::errc ignored{};
  return parse_whole<std::int64_t>(value.Scalar(), ignored);
}

std::int64_t read_integer(const Field& field, std::int64_t low, std::int64_t high) {
  const std::optional<std::int64_t> value = plain_integer(field.node);
  const std::string range = std::to_string(low) + ".." + std::to_string(high);
  if (!value) reject(field, "expected an integer in " + range + ", found " + found(field.node));
  if (*value < low || *value > high) reject(field, std::to_string(*value) + " is outside " + range);
  return *value;
}

std::uint64_t read_unsigned(const Field& field) {
  std::errc ignored{};
  const std::optional<std::uint64_t> value =
      is_plain_scalar(field.node) ? parse_whole<std::uint64_t>(field.node.Scalar(), ignored) : std::nullopt;
  if (!value) reject(field, "expected an integer in 0..18446744073709551615, found " + found(field.node));
  return *value;
}

bool read_bool(const Field& field) {
  if (is_plain_scalar(field.node) && field.node.Scalar() == "true") return true;
  if (is_plain_scalar(field.node) && field.node.Scalar() == "false") return false;
  reject(field, "expected true or false, found " + found(field.node));
}

std::string read_text(const Field& field) {
  if (!field.node.IsScalar() || field.node.Scalar().empty()) reject(field, "expected text, found " + found(field.node));
  return field.node.Scalar();
}

std::vector<Field> read_sequence(const Field& field) {
  if (field.node.IsNull()) return {};
  if (!field.node.IsSequence()) reject(field, "expected a list, found " + found(field.node));
  std::vector<Field> elements;
  for (std::size_t index = 0; index < field.node.size(); ++index) {
    const YAML::Node element = field.node[index];
    elements.push_back({element, field.path + "[" + std::to_string(index) + "]", line_of(element, field.line)});
  }
  return elements;
}

std::string number_text(float value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

}  // namespace leash::config
