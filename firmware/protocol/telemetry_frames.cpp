#include "firmware/protocol/telemetry_frames.hpp"

#include <cmath>

#include "firmware/protocol/byte_codec.hpp"
#include "firmware/protocol/can_id_map.hpp"
#include "firmware/protocol/status_byte.hpp"

namespace twip::protocol {
namespace {

constexpr uint8_t kTelemetryDlc = 8;

int16_t quantise(float value, float lsb) {
  if (std::isnan(value)) return kTelemetryNotAvailable;
  const float counts = std::round(value / lsb);
  if (!(counts < 32767.0f)) return 32767;
  if (!(counts > -32767.0f)) return -32767;
  return static_cast<int16_t>(counts);
}

uint16_t saturate_u16(uint32_t v) { return v > 0xFFFFu ? uint16_t{0xFFFF} : static_cast<uint16_t>(v); }
uint8_t saturate_u8(uint32_t v) { return v > 0xFFu ? uint8_t{0xFF} : static_cast<uint8_t>(v); }

constexpr float kPi = 3.14159265358979f;
constexpr uint8_t kStatusDisarming = 1u << 0;
constexpr uint8_t kStatusArmReady = 1u << 1;
constexpr uint8_t kStatusLinkFresh = 1u << 2;
constexpr uint8_t kStatusConfigInvalid = 1u << 3;
constexpr uint8_t kStatusSourceShift = 4;
constexpr uint8_t kStatusSource = 3u << kStatusSourceShift;
constexpr uint8_t kStatusParamsUnapplied = 1u << 6;
constexpr uint8_t kStatusTrackingHold = 1u << 7;
constexpr uint8_t kStatusFlags = kStatusDisarming | kStatusArmReady | kStatusLinkFresh | kStatusConfigInvalid |
                                 kStatusSource | kStatusParamsUnapplied | kStatusTrackingHold;

// The heading grows without bound while turning; the frame shows it modulo one turn.
float wrap_pi(float a) {
  if (!std::isfinite(a)) return a;
  const float w = a - 2.0f * kPi * std::floor((a + kPi) / (2.0f * kPi));
  return w < kPi ? w : -kPi;
}

// One turn is [-kHeadingHalfTurn, kHeadingHalfTurn) counts: +pi rounds to the count of -pi, so
// every heading has one code and a decoded heading re-encodes to its own code.
constexpr int16_t kHeadingHalfTurn = 31416;  // pi / 1e-4 rad, rounded

int16_t heading_counts(float heading_rad) {
  const int16_t c = quantise(wrap_pi(heading_rad), kTelemetryAngleLsbRad);
  return c >= kHeadingHalfTurn ? static_cast<int16_t>(-kHeadingHalfTurn) : c;
}

hal::CanFrame make_frame(uint32_t id) {
  hal::CanFrame f;
  f.id = id;
  f.dlc = kTelemetryDlc;
  return f;
}

DecodeError check(const hal::CanFrame& f, uint32_t id) { return check_fixed_frame(f, id, kTelemetryDlc); }

// Scaled field at byte offset `at`; false if it holds "not available".
bool read_scaled(const hal::CanFrame& f, size_t at, float lsb, float& out) {
  const int16_t raw = get_i16_le(&f.data[at]);
  if (raw == kTelemetryNotAvailable) return false;
  out = static_cast<float>(raw) * lsb;
  return true;
}

}  // namespace

hal::CanFrame encode_telemetry_state(const ControlOutput& output) {
  const Telemetry& t = output.telemetry;
  hal::CanFrame f = make_frame(kTelemetryStateId);
  f.data[0] = static_cast<uint8_t>(t.mode);
  f.data[1] = static_cast<uint8_t>(t.fault);
  put_i16_le(&f.data[2], quantise(t.theta_b_rad, kTelemetryAngleLsbRad));
  put_i16_le(&f.data[4], quantise(t.alpha_hat_rad, kTelemetryAngleLsbRad));
  put_i16_le(&f.data[6], quantise(t.theta_b_ref_rad, kTelemetryAngleLsbRad));
  return f;
}

hal::CanFrame encode_telemetry_torque(const ControlOutput& output) {
  hal::CanFrame f = make_frame(kTelemetryTorqueId);
  put_i16_le(&f.data[0], quantise(output.actuator.torque_nm[kLeftWheel], kTelemetryWheelTorqueLsbNm));
  put_i16_le(&f.data[2], quantise(output.actuator.torque_nm[kRightWheel], kTelemetryWheelTorqueLsbNm));
  put_i16_le(&f.data[4], quantise(output.telemetry.tau_cmd_nm, kTelemetryPlanarTorqueLsbNm));
  f.data[6] = flags_byte(output.actuator.enable, output.telemetry.saturated);
  return f;
}

hal::CanFrame encode_telemetry_timing(const hal::LoopTiming& timing) {
  hal::CanFrame f = make_frame(kTelemetryTimingId);
  put_u16_le(&f.data[0], saturate_u16(timing.period_us));
  put_u16_le(&f.data[2], saturate_u16(timing.wake_latency_us));
  put_u16_le(&f.data[4], saturate_u16(timing.compute_us));
  put_u16_le(&f.data[6], saturate_u16(timing.overruns));
  return f;
}

hal::CanFrame encode_telemetry_status(const TelemetryStatus& st) {
  hal::CanFrame f = make_frame(kTelemetryStatusId);
  put_i16_le(&f.data[0], heading_counts(st.heading_rad));
  put_i16_le(&f.data[2], quantise(st.yaw_rate_radps, kTelemetryYawRateLsbRadps));
  put_i16_le(&f.data[4], quantise(st.yaw_rate_ref_radps, kTelemetryYawRateLsbRadps));
  f.data[6] = static_cast<uint8_t>((st.disarming ? kStatusDisarming : 0u) | (st.arm_ready ? kStatusArmReady : 0u) |
                                   (st.link_fresh ? kStatusLinkFresh : 0u) |
                                   (st.config_error != 0 ? kStatusConfigInvalid : 0u) |
                                   ((st.config_source & 3u) << kStatusSourceShift) |
                                   (st.params_unapplied ? kStatusParamsUnapplied : 0u) |
                                   (st.tracking_hold ? kStatusTrackingHold : 0u));
  f.data[7] = st.config_error;
  return f;
}

hal::CanFrame encode_telemetry_link(const TelemetryLink& l) {
  hal::CanFrame f = make_frame(kTelemetryLinkId);
  put_u16_le(&f.data[0], saturate_u16(l.bad_checksum));
  put_u16_le(&f.data[2], saturate_u16(l.out_of_range));
  put_u16_le(&f.data[4], saturate_u16(l.bad_format));
  f.data[6] = saturate_u8(l.repeated_counter);
  f.data[7] = saturate_u8(l.skipped_counter);
  return f;
}

Decoded<TelemetryState> decode_telemetry_state(const hal::CanFrame& frame) {
  const DecodeError e = check(frame, kTelemetryStateId);
  if (e != DecodeError::kNone) return decode_failure<TelemetryState>(e);
  if (!valid_mode_byte(frame.data[0]) || !valid_fault_byte(frame.data[1])) {
    return decode_failure<TelemetryState>(DecodeError::kBadValue);
  }
  TelemetryState s;
  s.mode = static_cast<Mode>(frame.data[0]);
  s.fault = static_cast<FaultCode>(frame.data[1]);
  if (!read_scaled(frame, 2, kTelemetryAngleLsbRad, s.theta_b_rad) ||
      !read_scaled(frame, 4, kTelemetryAngleLsbRad, s.alpha_hat_rad) ||
      !read_scaled(frame, 6, kTelemetryAngleLsbRad, s.theta_b_ref_rad)) {
    return decode_failure<TelemetryState>(DecodeError::kNonFinite);
  }
  return {s, DecodeError::kNone};
}

Decoded<TelemetryTorque> decode_telemetry_torque(const hal::CanFrame& frame) {
  const DecodeError e = check(frame, kTelemetryTorqueId);
  if (e != DecodeError::kNone) return decode_failure<TelemetryTorque>(e);
  if (!valid_flags_byte(frame.data[6]) || frame.data[7] != 0) {
    return decode_failure<TelemetryTorque>(DecodeError::kBadValue);
  }
  TelemetryTorque t;
  if (!read_scaled(frame, 0, kTelemetryWheelTorqueLsbNm, t.torque_nm[kLeftWheel]) ||
      !read_scaled(frame, 2, kTelemetryWheelTorqueLsbNm, t.torque_nm[kRightWheel]) ||
      !read_scaled(frame, 4, kTelemetryPlanarTorqueLsbNm, t.tau_cmd_nm)) {
    return decode_failure<TelemetryTorque>(DecodeError::kNonFinite);
  }
  t.enable = (frame.data[6] & kFlagEnable) != 0;
  t.saturated = (frame.data[6] & kFlagSaturated) != 0;
  return {t, DecodeError::kNone};
}

Decoded<hal::LoopTiming> decode_telemetry_timing(const hal::CanFrame& frame) {
  const DecodeError e = check(frame, kTelemetryTimingId);
  if (e != DecodeError::kNone) return decode_failure<hal::LoopTiming>(e);
  hal::LoopTiming t;
  t.period_us = get_u16_le(&frame.data[0]);
  t.wake_latency_us = get_u16_le(&frame.data[2]);
  t.compute_us = get_u16_le(&frame.data[4]);
  t.overruns = get_u16_le(&frame.data[6]);
  return {t, DecodeError::kNone};
}

Decoded<TelemetryStatus> decode_telemetry_status(const hal::CanFrame& frame) {
  const DecodeError e = check(frame, kTelemetryStatusId);
  if (e != DecodeError::kNone) return decode_failure<TelemetryStatus>(e);
  const uint8_t flags = frame.data[6];
  const bool invalid = (flags & kStatusConfigInvalid) != 0;
  const uint8_t source = static_cast<uint8_t>((flags & kStatusSource) >> kStatusSourceShift);
  if ((flags & ~kStatusFlags) != 0 || invalid != (frame.data[7] != 0) || source > kMaxConfigSource) {
    return decode_failure<TelemetryStatus>(DecodeError::kBadValue);
  }
  TelemetryStatus s;
  if (!read_scaled(frame, 0, kTelemetryAngleLsbRad, s.heading_rad) ||
      !read_scaled(frame, 2, kTelemetryYawRateLsbRadps, s.yaw_rate_radps) ||
      !read_scaled(frame, 4, kTelemetryYawRateLsbRadps, s.yaw_rate_ref_radps)) {
    return decode_failure<TelemetryStatus>(DecodeError::kNonFinite);
  }
  const int16_t heading = get_i16_le(&frame.data[0]);
  if (heading != kTelemetryNotAvailable && (heading < -kHeadingHalfTurn || heading >= kHeadingHalfTurn)) {
    return decode_failure<TelemetryStatus>(DecodeError::kOutOfRange);
  }
  s.disarming = (flags & kStatusDisarming) != 0;
  s.arm_ready = (flags & kStatusArmReady) != 0;
  s.link_fresh = (flags & kStatusLinkFresh) != 0;
  s.config_error = frame.data[7];
  s.config_source = source;
  s.params_unapplied = (flags & kStatusParamsUnapplied) != 0;
  s.tracking_hold = (flags & kStatusTrackingHold) != 0;
  return {s, DecodeError::kNone};
}

Decoded<TelemetryLink> decode_telemetry_link(const hal::CanFrame& frame) {
  const DecodeError e = check(frame, kTelemetryLinkId);
  if (e != DecodeError::kNone) return decode_failure<TelemetryLink>(e);
  TelemetryLink l;
  l.bad_checksum = get_u16_le(&frame.data[0]);
  l.out_of_range = get_u16_le(&frame.data[2]);
  l.bad_format = get_u16_le(&frame.data[4]);
  l.repeated_counter = frame.data[6];
  l.skipped_counter = frame.data[7];
  return {l, DecodeError::kNone};
}

}  // namespace twip::protocol
