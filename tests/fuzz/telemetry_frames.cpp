// Scaled telemetry frames (0x110-0x112, status and link 0x120/0x121). Properties: a state,
// torque or timing frame re-encodes, from the decoded values put back into a ControlOutput /
// LoopTiming, to the very frame (the int16 scaling is exact in float); status and link
// frames decode -> encode -> decode to the same values; decoded values are finite.
#include <cmath>

#include "firmware/protocol/telemetry_frames.hpp"
#include "fuzz_input.hpp"

using namespace twip;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::FuzzInput in(data, size);
  const hal::CanFrame f = in.frame();
  ControlOutput out;
  Telemetry& t = out.telemetry;
  if (const auto d = protocol::decode_telemetry_state(f); d.ok()) {
    TWIP_FUZZ_CHECK(std::isfinite(d.value.theta_b_rad) && std::isfinite(d.value.alpha_hat_rad) &&
                    std::isfinite(d.value.theta_b_ref_rad));
    t.mode = d.value.mode;
    t.fault = d.value.fault;
    t.theta_b_rad = d.value.theta_b_rad;
    t.alpha_hat_rad = d.value.alpha_hat_rad;
    t.theta_b_ref_rad = d.value.theta_b_ref_rad;
    TWIP_FUZZ_CHECK(protocol::encode_telemetry_state(out) == f);
  }
  if (const auto d = protocol::decode_telemetry_torque(f); d.ok()) {
    out.actuator.torque_nm = d.value.torque_nm;
    out.actuator.enable = d.value.enable;
    t.tau_cmd_nm = d.value.tau_cmd_nm;
    t.saturated = d.value.saturated;
    TWIP_FUZZ_CHECK(std::isfinite(t.tau_cmd_nm) && std::isfinite(out.actuator.torque_nm[0]) &&
                    std::isfinite(out.actuator.torque_nm[1]));
    TWIP_FUZZ_CHECK(protocol::encode_telemetry_torque(out) == f);
  }
  if (const auto d = protocol::decode_telemetry_timing(f); d.ok())
    TWIP_FUZZ_CHECK(protocol::encode_telemetry_timing(d.value) == f);
  if (const auto d = protocol::decode_telemetry_status(f); d.ok()) {
    const protocol::TelemetryStatus& a = d.value;
    TWIP_FUZZ_CHECK(std::isfinite(a.heading_rad) && std::isfinite(a.yaw_rate_radps) && std::isfinite(a.yaw_rate_ref_radps));
    const auto again = protocol::decode_telemetry_status(protocol::encode_telemetry_status(a));
    TWIP_FUZZ_CHECK(again.ok());
    const protocol::TelemetryStatus& b = again.value;
    TWIP_FUZZ_CHECK(a.heading_rad == b.heading_rad && a.yaw_rate_radps == b.yaw_rate_radps &&
                    a.yaw_rate_ref_radps == b.yaw_rate_ref_radps && a.disarming == b.disarming &&
                    a.arm_ready == b.arm_ready && a.link_fresh == b.link_fresh && a.config_error == b.config_error &&
                    a.tracking_hold == b.tracking_hold);
  }
  if (const auto d = protocol::decode_telemetry_link(f); d.ok()) {
    const protocol::TelemetryLink& a = d.value;
    const auto again = protocol::decode_telemetry_link(protocol::encode_telemetry_link(a));
    TWIP_FUZZ_CHECK(again.ok());
    const protocol::TelemetryLink& b = again.value;
    TWIP_FUZZ_CHECK(a.bad_checksum == b.bad_checksum && a.out_of_range == b.out_of_range &&
                    a.bad_format == b.bad_format && a.repeated_counter == b.repeated_counter &&
                    a.skipped_counter == b.skipped_counter);
  }
  return 0;
}
