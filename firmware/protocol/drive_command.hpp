#pragma once
// The operator's drive command at 0x090 (standard id, dlc 8), sent by the remote (a radio
// receiver on the bus, twip-teleop, or a scenario's [[command]] timeline) at 50 Hz:
//   bytes 0-1  speed target, int16 LE, 0.001 m/s per LSB, forward positive
//   bytes 2-3  yaw-rate target, int16 LE, 0.001 rad/s per LSB, counter-clockwise positive
//   byte 4     request (OperatorRequest)
//   byte 5     bits 0-3 rolling counter (+1 mod 16 per frame), bits 4-7 zero
//   byte 6     reserved, zero
//   byte 7     CRC-8/SAE-J1850 over the id as 2 bytes LE, then bytes 0-6
// The id is in the checksum so a frame copied to another id fails its check. The decoder is
// stateless: the counter's sequence (repeated or skipped) is the receiver's to check.
// The request is a level held while the operator's button is held; the firmware acts on
// edges (none -> arm), except e-stop, which acts on every frame that carries it.

#include <cstdint>

#include "firmware/protocol/decode_result.hpp"
#include "hal/can_frame.hpp"

namespace twip::protocol {

inline constexpr float kMaxDriveSpeedMps = 2.0f;      // |speed| above it: kOutOfRange
inline constexpr float kMaxDriveYawRateRadps = 3.0f;  // |yaw rate| above it: kOutOfRange
inline constexpr float kDriveSpeedLsbMps = 1e-3f;
inline constexpr float kDriveYawRateLsbRadps = 1e-3f;
inline constexpr uint8_t kDriveCounterModulo = 16;

enum class OperatorRequest : uint8_t { kNone = 0, kArm = 1, kDisarm = 2, kEstop = 3, kReset = 4 };

const char* to_string(OperatorRequest request);

struct DriveCommand {
  float speed_mps = 0.0f;       // path speed target, forward positive
  float yaw_rate_radps = 0.0f;  // yaw-rate target, counter-clockwise (left) positive
  OperatorRequest request = OperatorRequest::kNone;
  uint8_t counter = 0;          // rolling 0..15

  friend bool operator==(const DriveCommand&, const DriveCommand&) = default;
};

// Values are rounded to the nearest LSB; the counter is taken mod 16. A value beyond the
// int16 range saturates and a NaN becomes INT16_MIN: the receiver rejects either as
// kOutOfRange instead of driving at a clipped speed.
hal::CanFrame encode_drive_command(const DriveCommand& c);

// Checks, in order: id/format, remote, dlc 8 (check_fixed_frame), checksum (kBadChecksum),
// reserved bits and the request value (kBadValue), speed and yaw-rate limits (kOutOfRange).
Decoded<DriveCommand> decode_drive_command(const hal::CanFrame& f);

}  // namespace twip::protocol
