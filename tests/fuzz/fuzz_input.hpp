#pragma once
// What every fuzz target shares: libFuzzer's bytes read as structured values, and a
// property check that aborts, so that libFuzzer saves the input as a crash reproducer.
//
// A CAN frame is 14 bytes: flags (bit 0 extended, bit 1 remote), id (4, little-endian,
// masked to its format's 11 or 29 bits as every backend delivers it), dlc (1, low nibble:
// 9-15 are what a 4-bit DLC field can hold, beyond the 8 bytes a backend keeps), data (8;
// bytes past dlc are zeroed, the hal::CanFrame contract). A short tail is padded with zeros.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "hal/can_frame.hpp"

namespace twip::fuzz {

inline constexpr size_t kFrameBytes = 14;

class FuzzInput {
 public:
  FuzzInput(const uint8_t* data, size_t size) : data_(data), size_(size) {}

  bool empty() const { return pos_ >= size_; }
  uint8_t u8() { return pos_ < size_ ? data_[pos_++] : 0; }
  uint32_t u32() {
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(u8()) << (8 * i);
    return v;
  }

  hal::CanFrame frame() {
    hal::CanFrame f;
    const uint8_t flags = u8();
    f.extended = (flags & 1u) != 0;
    f.remote = (flags & 2u) != 0;
    f.id = u32() & (f.extended ? hal::kCanExtendedIdMask : hal::kCanStandardIdMask);
    f.dlc = static_cast<uint8_t>(u8() & 0x0Fu);
    for (size_t i = 0; i < hal::kCanMaxDlc; ++i) {
      const uint8_t b = u8();
      f.data[i] = i < f.dlc ? b : 0;
    }
    return f;
  }

  std::vector<hal::CanFrame> frames() {
    std::vector<hal::CanFrame> out;
    while (!empty()) out.push_back(frame());
    return out;
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

// The bytes of `f` in the layout FuzzInput::frame() reads (seed corpora are written with it).
inline std::string frame_bytes(const hal::CanFrame& f) {
  std::string s;
  s.push_back(static_cast<char>((f.extended ? 1 : 0) | (f.remote ? 2 : 0)));
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((f.id >> (8 * i)) & 0xFFu));
  s.push_back(static_cast<char>(f.dlc));
  for (uint8_t b : f.data) s.push_back(static_cast<char>(b));
  return s;
}

[[noreturn]] inline void property_failed(const char* what, const char* file, int line) {
  std::fprintf(stderr, "fuzz property violated: %s (%s:%d)\n", what, file, line);
  std::abort();
}

}  // namespace twip::fuzz

#define TWIP_FUZZ_CHECK(cond) \
  ((cond) ? static_cast<void>(0) : ::twip::fuzz::property_failed(#cond, __FILE__, __LINE__))
