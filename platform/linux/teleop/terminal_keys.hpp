#pragma once
// The keyboard of a terminal in raw mode: RawTerminal switches the terminal on a file
// descriptor to non-canonical, no-echo, no-signal input and restores the saved settings when
// destroyed; KeyDecoder turns the bytes read into keys (arrow keys arrive as ESC [ A..D).

#include <termios.h>

#include <cstdint>
#include <optional>

namespace twip::platform {

class RawTerminal {
 public:
  // Throws std::invalid_argument when `fd` is not a terminal.
  explicit RawTerminal(int fd);
  ~RawTerminal();
  RawTerminal(const RawTerminal&) = delete;
  RawTerminal& operator=(const RawTerminal&) = delete;

 private:
  int fd_;
  termios saved_{};
};

enum class Key : uint8_t { kUp, kDown, kLeft, kRight, kSpace, kArm, kDisarm, kEstop, kReset, kQuit };

class KeyDecoder {
 public:
  // One byte from the terminal; a key when it completes one (unknown keys give nothing).
  std::optional<Key> feed(uint8_t byte);

 private:
  uint8_t escape_ = 0;  // bytes of an ESC [ x sequence seen so far
};

}  // namespace twip::platform
