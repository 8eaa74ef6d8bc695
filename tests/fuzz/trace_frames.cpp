// Trace frames (0x113-0x116). Property: an accepted frame re-encodes, from the decoded
// values put back into a ControlOutput, to the very frame (NaN payloads included).
#include "firmware/protocol/trace_frames.hpp"
#include "fuzz_input.hpp"

using namespace twip;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::FuzzInput in(data, size);
  const hal::CanFrame f = in.frame();
  ControlOutput out;
  Telemetry& t = out.telemetry;
  if (const auto d = protocol::decode_trace_reference(f); d.ok()) {
    t.pos_ref_m = d.value.pos_ref_m;
    t.vel_ref_mps = d.value.vel_ref_mps;
    TWIP_FUZZ_CHECK(protocol::encode_trace_reference(out) == f);
  }
  if (const auto d = protocol::decode_trace_estimate(f); d.ok()) {
    t.theta_b_ref_rad = d.value.theta_b_ref_rad;
    t.alpha_hat_rad = d.value.alpha_hat_rad;
    TWIP_FUZZ_CHECK(protocol::encode_trace_estimate(out) == f);
  }
  if (const auto d = protocol::decode_trace_position(f); d.ok()) {
    t.pos_m = d.value.pos_m;
    t.vel_mps = d.value.vel_mps;
    TWIP_FUZZ_CHECK(protocol::encode_trace_position(out) == f);
  }
  if (const auto d = protocol::decode_trace_command(f); d.ok()) {
    t.tau_cmd_nm = d.value.tau_cmd_nm;
    t.mode = d.value.mode;
    t.fault = d.value.fault;
    t.saturated = d.value.saturated;
    t.tracking_hold = d.value.tracking_hold;
    out.actuator.enable = d.value.enable;
    TWIP_FUZZ_CHECK(protocol::encode_trace_command(out) == f);
  }
  return 0;
}
