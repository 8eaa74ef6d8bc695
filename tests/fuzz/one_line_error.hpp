#pragma once
// The shape of the one-line errors the tools print for bad input, checked by the fuzz
// targets of the loader and the argument parsers.

#include <cctype>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_input.hpp"

namespace twip::fuzz {

inline bool single_line(std::string_view s) {
  return !s.empty() && s.find('\n') == std::string_view::npos && s.find('\r') == std::string_view::npos;
}

// "FILE:LINE: key 'KEY': REASON" or "FILE:LINE: malformed TOML: REASON", LINE >= 1, KEY and
// REASON non-empty (scenario_error.hpp).
inline bool scenario_error_shape(std::string_view msg, std::string_view file) {
  if (!single_line(msg) || !msg.starts_with(file) || msg.size() <= file.size() || msg[file.size()] != ':') return false;
  std::size_t i = file.size() + 1;
  const std::size_t digits = i;
  while (i < msg.size() && std::isdigit(static_cast<unsigned char>(msg[i]))) ++i;
  if (i == digits || msg[digits] == '0') return false;
  std::string_view rest = msg.substr(i);
  if (rest.starts_with(": malformed TOML: ")) return rest.size() > 18;
  if (!rest.starts_with(": key '")) return false;
  rest.remove_prefix(7);
  const std::size_t close = rest.find("': ");
  return close != std::string_view::npos && close > 0 && rest.size() > close + 3;
}

// A loader's ScenarioError must have that shape: else the input is a reproducer.
inline void check_scenario_error(const char* what, std::string_view file) {
  if (scenario_error_shape(what, file)) return;
  std::fprintf(stderr, "bad error line: %s\n", what);
  property_failed("a ScenarioError of one line naming file, line and key", __FILE__, __LINE__);
}

// The input as argv (without argv[0]): arguments separated by NUL bytes.
inline std::vector<std::string> split_args(const uint8_t* data, size_t size) {
  std::vector<std::string> args(1);
  for (size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      args.emplace_back();
    } else {
      args.back().push_back(static_cast<char>(data[i]));
    }
  }
  if (args.size() == 1 && args.front().empty()) args.clear();
  return args;
}

}  // namespace twip::fuzz
