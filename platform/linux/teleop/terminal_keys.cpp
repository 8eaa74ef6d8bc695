#include "platform/linux/teleop/terminal_keys.hpp"

#include <unistd.h>

#include <stdexcept>

namespace twip::platform {

namespace {
constexpr uint8_t kEsc = 0x1B;
constexpr uint8_t kCtrlC = 0x03;
constexpr uint8_t kCtrlD = 0x04;
}  // namespace

RawTerminal::RawTerminal(int fd) : fd_(fd) {
  if (!isatty(fd) || tcgetattr(fd, &saved_) != 0)
    throw std::invalid_argument("keyboard mode needs a terminal on stdin (or use --joystick / --script)");
  termios raw = saved_;
  raw.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO | ISIG | IEXTEN));
  raw.c_iflag &= static_cast<tcflag_t>(~(IXON | ICRNL));
  raw.c_cc[VMIN] = 0;  // reads return what is there; the main loop polls
  raw.c_cc[VTIME] = 0;
  tcsetattr(fd, TCSAFLUSH, &raw);
}

RawTerminal::~RawTerminal() { tcsetattr(fd_, TCSAFLUSH, &saved_); }

std::optional<Key> KeyDecoder::feed(uint8_t b) {
  if (escape_ == 1) {
    escape_ = b == '[' ? 2 : 0;
    return std::nullopt;
  }
  if (escape_ == 2) {
    escape_ = 0;
    switch (b) {
      case 'A': return Key::kUp;
      case 'B': return Key::kDown;
      case 'C': return Key::kRight;
      case 'D': return Key::kLeft;
      default: return std::nullopt;
    }
  }
  switch (b) {
    case kEsc: escape_ = 1; return std::nullopt;
    case ' ': return Key::kSpace;
    case 'a': return Key::kArm;
    case 'd': return Key::kDisarm;
    case 'e': return Key::kEstop;
    case 'r': return Key::kReset;
    case 'q':
    case kCtrlC:
    case kCtrlD: return Key::kQuit;
    default: return std::nullopt;
  }
}

}  // namespace twip::platform
