#include "firmware/protocol/drive_command.hpp"

#include <cmath>

#include "firmware/protocol/byte_codec.hpp"
#include "firmware/protocol/can_id_map.hpp"
#include "firmware/protocol/crc8_sae_j1850.hpp"

namespace twip::protocol {
namespace {

constexpr uint8_t kDriveCommandDlc = 8;
constexpr uint8_t kCounterMask = kDriveCounterModulo - 1;
constexpr size_t kCrcByte = 7;
// The limits in LSB counts, compared as integers so no float rounding decides a boundary.
constexpr int kMaxSpeedCounts = 2000;
constexpr int kMaxYawRateCounts = 3000;
constexpr bool is_limit(int counts, float lsb, float limit) {
  const float d = static_cast<float>(counts) * lsb - limit;
  return d < 0.5f * lsb && d > -0.5f * lsb;
}
static_assert(is_limit(kMaxSpeedCounts, kDriveSpeedLsbMps, kMaxDriveSpeedMps));
static_assert(is_limit(kMaxYawRateCounts, kDriveYawRateLsbRadps, kMaxDriveYawRateRadps));

int16_t quantise(float value, float lsb) {
  if (std::isnan(value)) return INT16_MIN;
  const float counts = std::round(value / lsb);
  if (!(counts < 32767.0f)) return 32767;
  if (!(counts > -32768.0f)) return INT16_MIN;
  return static_cast<int16_t>(counts);
}

uint8_t checksum(uint32_t id, const hal::CanFrame& f) {
  Crc8SaeJ1850 crc;
  crc.add(static_cast<uint8_t>(id));
  crc.add(static_cast<uint8_t>(id >> 8));
  crc.add(f.data.data(), kCrcByte);
  return crc.value();
}

bool defined(uint8_t request) {
  switch (static_cast<OperatorRequest>(request)) {
    case OperatorRequest::kNone:
    case OperatorRequest::kArm:
    case OperatorRequest::kDisarm:
    case OperatorRequest::kEstop:
    case OperatorRequest::kReset:
      return true;
  }
  return false;
}

bool within(int16_t counts, int limit) { return counts >= -limit && counts <= limit; }

}  // namespace

const char* to_string(OperatorRequest request) {
  switch (request) {
    case OperatorRequest::kNone: return "none";
    case OperatorRequest::kArm: return "arm";
    case OperatorRequest::kDisarm: return "disarm";
    case OperatorRequest::kEstop: return "estop";
    case OperatorRequest::kReset: return "reset";
  }
  return "undefined";
}

hal::CanFrame encode_drive_command(const DriveCommand& c) {
  hal::CanFrame f;
  f.id = kDriveCommandId;
  f.dlc = kDriveCommandDlc;
  put_i16_le(&f.data[0], quantise(c.speed_mps, kDriveSpeedLsbMps));
  put_i16_le(&f.data[2], quantise(c.yaw_rate_radps, kDriveYawRateLsbRadps));
  f.data[4] = static_cast<uint8_t>(c.request);
  f.data[5] = static_cast<uint8_t>(c.counter & kCounterMask);
  f.data[kCrcByte] = checksum(f.id, f);
  return f;
}

Decoded<DriveCommand> decode_drive_command(const hal::CanFrame& f) {
  if (const DecodeError e = check_fixed_frame(f, kDriveCommandId, kDriveCommandDlc); e != DecodeError::kNone) {
    return decode_failure<DriveCommand>(e);
  }
  if (f.data[kCrcByte] != checksum(f.id, f)) return decode_failure<DriveCommand>(DecodeError::kBadChecksum);
  if (!defined(f.data[4]) || (f.data[5] & ~kCounterMask) != 0 || f.data[6] != 0) {
    return decode_failure<DriveCommand>(DecodeError::kBadValue);
  }
  const int16_t speed = get_i16_le(&f.data[0]);
  const int16_t yaw_rate = get_i16_le(&f.data[2]);
  if (!within(speed, kMaxSpeedCounts) || !within(yaw_rate, kMaxYawRateCounts)) {
    return decode_failure<DriveCommand>(DecodeError::kOutOfRange);
  }
  DriveCommand c;
  c.speed_mps = static_cast<float>(speed) * kDriveSpeedLsbMps;
  c.yaw_rate_radps = static_cast<float>(yaw_rate) * kDriveYawRateLsbRadps;
  c.request = static_cast<OperatorRequest>(f.data[4]);
  c.counter = f.data[5];
  return {c, DecodeError::kNone};
}

}  // namespace twip::protocol
