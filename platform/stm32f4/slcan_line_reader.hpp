#pragma once
// Cuts an SLCAN byte stream into lines for slcan::decode_line. A CR ends a line; a BEL ends
// one too, as in Linux's slcan driver: after a partial line it completes that line, on its
// own it is the line "\a" (the adapter's error reply, which has no CR); an LF straight after
// a line end is skipped (tools that send CR LF). A line longer than any
// SLCAN line is dropped up to its CR and counted, so a stream that lost a CR resynchronises
// on the next one.

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/slcan_codec.hpp"

namespace twip::slcan {

class LineReader {
 public:
  // True when `byte` completed a line: line()/size() hold it until the next push.
  bool push(uint8_t byte) {
    const char c = static_cast<char>(byte);
    if (complete_) {
      size_ = 0;
      complete_ = false;
    }
    if (c == kErrorReply && size_ == 0 && !discarding_) {
      buf_[0] = kErrorReply;
      size_ = 1;
      return complete_ = true;
    }
    if (c == kEndOfLine || c == kErrorReply) {
      if (discarding_) {
        discarding_ = false;
        size_ = 0;
        return false;
      }
      return complete_ = true;
    }
    if (c == '\n' && size_ == 0) return false;
    if (discarding_) return false;
    if (size_ == buf_.size()) {
      ++dropped_;
      discarding_ = true;
      size_ = 0;
      return false;
    }
    buf_[size_++] = c;
    return false;
  }

  const char* line() const { return buf_.data(); }
  size_t size() const { return size_; }
  // Lines dropped as too long.
  uint32_t dropped() const { return dropped_; }

 private:
  std::array<char, kMaxLineBytes - 1> buf_{};  // a line without its CR
  size_t size_ = 0;
  bool complete_ = false;
  bool discarding_ = false;
  uint32_t dropped_ = 0;
};

}  // namespace twip::slcan
