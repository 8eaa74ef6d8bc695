#pragma once
// The tools' bad-input errors are one line (file, line, key, reason), and part of each is
// text from the input: a file's string, a command-line argument. This makes any text one
// printable line: line breaks become spaces, other control characters '?', so an input can
// neither split an error line nor forge one.

#include <string>

namespace twip::sim {

inline std::string one_line(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') {
      c = ' ';
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      c = '?';
    }
  }
  return s;
}

}  // namespace twip::sim
