#pragma once
// Reads one TOML table of a scenario file strictly: every key must be read by the loader
// (anything left over is an unknown key), numbers must be finite and in range, and every
// failure is a ScenarioError naming the file, the line and the dotted key.

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include <toml++/toml.h>

namespace twip::sim {

enum class Bound { kFinite, kPositive, kNonNegative };

// Throws ScenarioError "FILE:LINE: key 'KEY': REASON" (line 0 is reported as 1).
[[noreturn]] void fail_at(const std::string& file, const toml::node* at, std::string_view key,
                          std::string_view reason);

// The whole text of the input file `path`, or a ScenarioError "PATH: cannot open WHAT file (no
// such file)" / "PATH: cannot read WHAT file" (`what`: "scenario", "robot", ...).
std::string read_input_file(const std::string& path, std::string_view what);

// The document `text` of `file`, or a ScenarioError "FILE:LINE: malformed TOML: ...".
toml::table parse_toml(std::string_view text, const std::string& file);

// The value of a number node (integer or float), or a ScenarioError naming `key`.
double number_value(const std::string& file, const toml::node& node, std::string_view key, Bound bound);

class TomlFields {
 public:
  // `path` is the dotted name of `table` ("" for the root), used in messages.
  TomlFields(const std::string& file, std::string path, const toml::table& table);

  double number(std::string_view key, Bound bound);
  std::optional<double> optional_number(std::string_view key, Bound bound);
  int64_t integer(std::string_view key, int64_t lo, int64_t hi);
  std::optional<int64_t> optional_integer(std::string_view key, int64_t lo, int64_t hi);
  std::string string(std::string_view key);
  std::optional<std::string> optional_string(std::string_view key);
  std::optional<bool> optional_bool(std::string_view key);
  const toml::array& array(std::string_view key);
  const toml::array* optional_array(std::string_view key);
  const toml::table& table(std::string_view key);
  const toml::table* optional_table(std::string_view key);

  // A node read earlier (for messages about a value's meaning rather than its type).
  const toml::node* node(std::string_view key) const;
  std::string key_path(std::string_view key) const;
  [[noreturn]] void fail(std::string_view key, std::string_view reason) const;
  // Throws on the first key no reader asked for; `hint` lists what the table accepts.
  void reject_unknown(std::string_view hint) const;

  const std::string& file() const { return file_; }

 private:
  const toml::node* take(std::string_view key, bool required);

  const std::string& file_;
  std::string path_;
  const toml::table& table_;
  std::set<std::string, std::less<>> read_;
};

}  // namespace twip::sim
