#pragma once
// Firmware telemetry on the bus, three 8-byte frames, little-endian, scaled int16 fields
// (-32768 = not available: the value was NaN; out-of-range values saturate at +-32767):
//   0x110 state : 0 mode, 1 fault, 2-3 theta_b (1e-4 rad), 4-5 alpha_hat (1e-4 rad),
//                 6-7 theta_b_ref (1e-4 rad)
//   0x111 torque: 0-1 left, 2-3 right (1e-3 Nm, wheel torque sent to the motors),
//                 4-5 tau_cmd (2e-3 Nm, planar), 6 flags (bit 0 enable, bit 1 saturated), 7 zero
//   0x112 timing: 0-1 period, 2-3 wake latency, 4-5 compute (us), 6-7 overruns, uint16 saturating
//   0x120 status: 0-1 heading (1e-4 rad, wrapped to [-pi, pi)), 2-3 yaw rate, 4-5 yaw-rate
//                 reference (1e-3 rad/s), 6 flags (bit 0 disarming, bit 1 arm ready, bit 2
//                 operator link fresh, bit 3 configuration invalid, bits 4-5 config source:
//                 0 compiled-in defaults, 1 store sector A, 2 store sector B; bit 6 params
//                 unapplied: a committed parameter set the loop does not run yet),
//                 7 config error (0 none, else the bad part, FirmwareAppParams::config_error_code)
//   0x121 link  : drive-command frames rejected, saturating: 0-1 bad checksum, 2-3 out of
//                 range, 4-5 bad format, 6 repeated counter, 7 skipped counter (uint8)
// The arm state is the state frame's mode and fault (FAULT + kEstop: e-stopped) with the
// status flags.
// A decoder rejects a frame holding "not available" with kNonFinite, like a NaN float.

#include <array>
#include <cstdint>

#include "firmware/protocol/decode_result.hpp"
#include "hal/can_frame.hpp"
#include "hal/loop_timing.hpp"
#include "hal/types/control_output.hpp"

namespace twip::protocol {

inline constexpr float kTelemetryAngleLsbRad = 1e-4f;
inline constexpr float kTelemetryWheelTorqueLsbNm = 1e-3f;
inline constexpr float kTelemetryPlanarTorqueLsbNm = 2e-3f;
inline constexpr float kTelemetryYawRateLsbRadps = 1e-3f;
inline constexpr int16_t kTelemetryNotAvailable = INT16_MIN;
inline constexpr uint8_t kMaxConfigSource = 2;  // config::StoreSource::kSectorB

struct TelemetryState {
  Mode mode = Mode::kBoot;
  FaultCode fault = FaultCode::kNone;
  float theta_b_rad = 0.0f;
  float alpha_hat_rad = 0.0f;
  float theta_b_ref_rad = 0.0f;
};

struct TelemetryTorque {
  std::array<float, kWheelCount> torque_nm{};  // per-wheel command, forward positive
  float tau_cmd_nm = 0.0f;                     // planar torque the controller asked for
  bool enable = false;
  bool saturated = false;
};

// The operator link's rejections by reason (firmware/app/operator_link.hpp).
struct TelemetryLink {
  uint32_t bad_checksum = 0;
  uint32_t out_of_range = 0;
  uint32_t bad_format = 0;
  uint32_t repeated_counter = 0;
  uint32_t skipped_counter = 0;
};

struct TelemetryStatus {
  float heading_rad = 0.0f;         // counter-clockwise from above positive
  float yaw_rate_radps = 0.0f;
  float yaw_rate_ref_radps = 0.0f;
  bool disarming = false;           // BALANCE after a disarm, ramping to rest
  bool arm_ready = false;           // STANDBY, upright, still, button released: a press arms
  bool link_fresh = false;          // a drive command was applied within the link timeout
  uint8_t config_error = 0;         // 0: parameters valid; else the bad part (never arms)
  uint8_t config_source = 0;        // where the running parameters came from at boot (config::StoreSource)
  bool params_unapplied = false;    // a committed parameter set the loop does not run yet
  bool tracking_hold = false;       // BALANCE, stopped by the runaway monitor: at rest until disarm
  TelemetryLink link{};             // sent in its own frame, encode_telemetry_link
};

hal::CanFrame encode_telemetry_state(const ControlOutput& output);
hal::CanFrame encode_telemetry_torque(const ControlOutput& output);
hal::CanFrame encode_telemetry_timing(const hal::LoopTiming& timing);

hal::CanFrame encode_telemetry_status(const TelemetryStatus& status);
hal::CanFrame encode_telemetry_link(const TelemetryLink& link);

Decoded<TelemetryState> decode_telemetry_state(const hal::CanFrame& frame);
Decoded<TelemetryTorque> decode_telemetry_torque(const hal::CanFrame& frame);
Decoded<hal::LoopTiming> decode_telemetry_timing(const hal::CanFrame& frame);
// The link counters are not in this frame (link is left zero).
Decoded<TelemetryStatus> decode_telemetry_status(const hal::CanFrame& frame);
Decoded<TelemetryLink> decode_telemetry_link(const hal::CanFrame& frame);

}  // namespace twip::protocol
