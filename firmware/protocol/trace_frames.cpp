#include "firmware/protocol/trace_frames.hpp"

#include "firmware/protocol/byte_codec.hpp"
#include "firmware/protocol/can_id_map.hpp"
#include "firmware/protocol/status_byte.hpp"

namespace twip::protocol {
namespace {

constexpr uint8_t kTraceDlc = 8;

hal::CanFrame pair_frame(uint32_t id, float a, float b) {
  hal::CanFrame f;
  f.id = id;
  f.dlc = kTraceDlc;
  put_f32_le(&f.data[0], a);
  put_f32_le(&f.data[4], b);
  return f;
}

DecodeError check(const hal::CanFrame& f, uint32_t id) { return check_fixed_frame(f, id, kTraceDlc); }

}  // namespace

hal::CanFrame encode_trace_reference(const ControlOutput& output) {
  return pair_frame(kTraceReferenceId, output.telemetry.pos_ref_m, output.telemetry.vel_ref_mps);
}

hal::CanFrame encode_trace_estimate(const ControlOutput& output) {
  return pair_frame(kTraceEstimateId, output.telemetry.theta_b_ref_rad, output.telemetry.alpha_hat_rad);
}

hal::CanFrame encode_trace_position(const ControlOutput& output) {
  return pair_frame(kTracePositionId, output.telemetry.pos_m, output.telemetry.vel_mps);
}

hal::CanFrame encode_trace_yaw(const ControlOutput& output) {
  return pair_frame(kTraceYawId, output.telemetry.yaw_rate_ref_radps, output.telemetry.yaw_rate_radps);
}

hal::CanFrame encode_trace_command(const ControlOutput& output) {
  const Telemetry& t = output.telemetry;
  hal::CanFrame f;
  f.id = kTraceCommandId;
  f.dlc = kTraceDlc;
  put_f32_le(&f.data[0], t.tau_cmd_nm);
  f.data[4] = static_cast<uint8_t>(t.mode);
  f.data[5] = static_cast<uint8_t>(t.fault);
  f.data[6] = static_cast<uint8_t>(flags_byte(output.actuator.enable, t.saturated) |
                                   (t.tracking_hold ? kTraceFlagTrackingHold : 0u));
  return f;
}

Decoded<TraceReference> decode_trace_reference(const hal::CanFrame& frame) {
  const DecodeError e = check(frame, kTraceReferenceId);
  if (e != DecodeError::kNone) return decode_failure<TraceReference>(e);
  return {TraceReference{get_f32_le(&frame.data[0]), get_f32_le(&frame.data[4])}, DecodeError::kNone};
}

Decoded<TraceEstimate> decode_trace_estimate(const hal::CanFrame& frame) {
  const DecodeError e = check(frame, kTraceEstimateId);
  if (e != DecodeError::kNone) return decode_failure<TraceEstimate>(e);
  return {TraceEstimate{get_f32_le(&frame.data[0]), get_f32_le(&frame.data[4])}, DecodeError::kNone};
}

Decoded<TracePosition> decode_trace_position(const hal::CanFrame& frame) {
  const DecodeError e = check(frame, kTracePositionId);
  if (e != DecodeError::kNone) return decode_failure<TracePosition>(e);
  return {TracePosition{get_f32_le(&frame.data[0]), get_f32_le(&frame.data[4])}, DecodeError::kNone};
}

Decoded<TraceYaw> decode_trace_yaw(const hal::CanFrame& frame) {
  const DecodeError e = check(frame, kTraceYawId);
  if (e != DecodeError::kNone) return decode_failure<TraceYaw>(e);
  return {TraceYaw{get_f32_le(&frame.data[0]), get_f32_le(&frame.data[4])}, DecodeError::kNone};
}

Decoded<TraceCommand> decode_trace_command(const hal::CanFrame& frame) {
  const DecodeError e = check(frame, kTraceCommandId);
  if (e != DecodeError::kNone) return decode_failure<TraceCommand>(e);
  if (!valid_mode_byte(frame.data[4]) || !valid_fault_byte(frame.data[5]) || !valid_flags_byte(frame.data[6] & ~kTraceFlagTrackingHold) ||
      frame.data[7] != 0) {
    return decode_failure<TraceCommand>(DecodeError::kBadValue);
  }
  TraceCommand c;
  c.tau_cmd_nm = get_f32_le(&frame.data[0]);
  c.mode = static_cast<Mode>(frame.data[4]);
  c.fault = static_cast<FaultCode>(frame.data[5]);
  c.enable = (frame.data[6] & kFlagEnable) != 0;
  c.saturated = (frame.data[6] & kFlagSaturated) != 0;
  c.tracking_hold = (frame.data[6] & kTraceFlagTrackingHold) != 0;
  return {c, DecodeError::kNone};
}

}  // namespace twip::protocol
