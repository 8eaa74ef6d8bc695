// Scaled telemetry frames (0x110-0x112). Property: an accepted frame re-encodes, from the
// decoded values put back into a ControlOutput / LoopTiming, to the very frame (the int16
// scaling is exact in float); decoded values are finite.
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
  return 0;
}
