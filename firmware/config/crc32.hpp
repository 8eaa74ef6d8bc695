#pragma once
// CRC-32/ISO-HDLC (the zlib/Ethernet CRC: reflected poly 0xEDB88320, init and xorout
// 0xFFFFFFFF; check value over "123456789" = 0xCBF43926), fed 32-bit words little-endian
// first. A 16-entry nibble table: 64 bytes of flash, two lookups a byte.

#include <cstdint>

namespace twip::config {

class Crc32 {
 public:
  constexpr void add(uint8_t byte) {
    crc_ = (crc_ >> 4) ^ kTable[(crc_ ^ byte) & 0x0Fu];
    crc_ = (crc_ >> 4) ^ kTable[(crc_ ^ (byte >> 4)) & 0x0Fu];
  }
  constexpr void add_word(uint32_t word) {
    for (int i = 0; i < 4; ++i) add(static_cast<uint8_t>(word >> (8 * i)));
  }
  constexpr uint32_t value() const { return crc_ ^ 0xFFFFFFFFu; }

 private:
  static constexpr uint32_t kTable[16] = {
      0x00000000u, 0x1DB71064u, 0x3B6E20C8u, 0x26D930ACu, 0x76DC4190u, 0x6B6B51F4u,
      0x4DB26158u, 0x5005713Cu, 0xEDB88320u, 0xF00F9344u, 0xD6D6A3E8u, 0xCB61B38Cu,
      0x9B64C2B0u, 0x86D3D2D4u, 0xA00AE278u, 0xBDBDF21Cu};
  uint32_t crc_ = 0xFFFFFFFFu;
};

}  // namespace twip::config
