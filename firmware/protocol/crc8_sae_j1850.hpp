#pragma once
// CRC-8/SAE-J1850 (poly 0x1D, init 0xFF, refin/refout false, xorout 0xFF; check value over
// "123456789" = 0x4B), the checksum AUTOSAR E2E profile 1 puts in safety-relevant CAN frames.
// Bitwise: eight bytes a frame do not justify a 256-byte table in flash.

#include <cstddef>
#include <cstdint>

namespace twip::protocol {

class Crc8SaeJ1850 {
 public:
  constexpr void add(uint8_t byte) {
    crc_ ^= byte;
    for (int bit = 0; bit < 8; ++bit) {
      crc_ = static_cast<uint8_t>((crc_ & 0x80u) != 0 ? (crc_ << 1) ^ kPoly : crc_ << 1);
    }
  }
  constexpr void add(const uint8_t* bytes, size_t n) {
    for (size_t i = 0; i < n; ++i) add(bytes[i]);
  }
  constexpr uint8_t value() const { return static_cast<uint8_t>(crc_ ^ kXorOut); }

 private:
  static constexpr uint8_t kPoly = 0x1D;
  static constexpr uint8_t kInit = 0xFF;
  static constexpr uint8_t kXorOut = 0xFF;
  uint8_t crc_ = kInit;
};

}  // namespace twip::protocol
