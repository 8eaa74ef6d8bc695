#pragma once
// cannelloni's UDP format, version 2 (the tunnel `cannelloni` bridges to SocketCAN):
//   header: version (1 byte, = 2), op code (1, DATA = 0), sequence number (1),
//           frame count (2, big-endian)
//   frames: can_id (4, big-endian, with <linux/can.h>'s EFF/RTR/ERR flag bits),
//           len (1; bit 7 set = CAN FD, then a flags byte follows), data (len bytes;
//           none for remote frames).
// Pure functions: a datagram that is not exactly this is rejected whole, with a reason.
// Upstream's parser (cannelloni parser.cpp) is looser in three places, where it ignores
// bytes after the counted frames, passes a classic frame longer than 8 bytes on (SocketCAN
// then refuses it), and delivers the frames before a bad one; here each rejects the whole
// datagram (tests/platform_linux/cannelloni_codec_test.cpp, "stricter than upstream").

#include <cstdint>
#include <span>
#include <vector>

#include "hal/can_frame.hpp"

namespace twip::platform {

inline constexpr uint8_t kCannelloniVersion = 2;
inline constexpr uint8_t kCannelloniOpData = 0;
inline constexpr size_t kCannelloniHeaderBytes = 5;
inline constexpr uint32_t kLinuxCanEffFlag = 0x80000000u;
inline constexpr uint32_t kLinuxCanRtrFlag = 0x40000000u;
inline constexpr uint32_t kLinuxCanErrFlag = 0x20000000u;
inline constexpr uint8_t kCannelloniFdFlag = 0x80;

enum class CannelloniError : uint8_t {
  kNone = 0,
  kTooShort,       // fewer bytes than a header
  kBadVersion,     // version is not 2
  kBadOpCode,      // not a DATA packet
  kTruncated,      // the count promises more frames or bytes than the datagram holds
  kBadLength,      // a classic frame longer than 8 bytes or an FD frame longer than 64
  kBadId,          // a standard id with bits above 0x7FF
  kTrailingBytes,  // bytes left after the counted frames
};

const char* to_string(CannelloniError error);

struct CannelloniPacket {
  uint8_t sequence = 0;
  std::vector<hal::CanFrame> frames;  // the classic data and remote frames, in order
  uint16_t skipped_frames = 0;        // well-formed CAN FD or error frames, not representable here
};

struct CannelloniDecoded {
  CannelloniPacket packet;
  CannelloniError error = CannelloniError::kNone;
  bool ok() const { return error == CannelloniError::kNone; }
};

// One DATA datagram carrying `frames` (at most 65535).
std::vector<uint8_t> encode_cannelloni(uint8_t sequence, std::span<const hal::CanFrame> frames);
CannelloniDecoded decode_cannelloni(std::span<const uint8_t> datagram);

}  // namespace twip::platform
