#include "firmware/protocol/odrive_cansimple.hpp"

#include <cmath>

#include "firmware/protocol/byte_codec.hpp"

namespace twip::protocol::odrive {
namespace {

constexpr uint8_t kResponseDlc = 8;
constexpr uint8_t kCommandDlc = 8;  // ODrive's DBC: every command but Estop is 8 bytes

hal::CanFrame make_frame(uint8_t node_id, Cmd cmd, uint8_t dlc) {
  hal::CanFrame f;
  f.id = frame_id(node_id, cmd);
  f.dlc = dlc;
  return f;
}

// Checks shared by every decoder; min_dlc..8 bytes accepted (8 exactly for responses).
DecodeError check(const hal::CanFrame& f, uint8_t node_id, Cmd cmd, uint8_t min_dlc) {
  if (f.extended || f.id != frame_id(node_id, cmd)) return DecodeError::kWrongId;
  if (f.remote) return DecodeError::kRemoteFrame;
  if (f.dlc < min_dlc || f.dlc > hal::kCanMaxDlc) return DecodeError::kWrongLength;
  return DecodeError::kNone;
}

}  // namespace

const char* generation_name(Generation g) { return g == Generation::k05 ? "0.5" : "0.6"; }

hal::CanFrame encode(uint8_t node_id, const Heartbeat& msg, Generation g) {
  hal::CanFrame f = make_frame(node_id, Cmd::kHeartbeat, kResponseDlc);
  put_u32_le(&f.data[0], msg.axis_error);
  f.data[4] = static_cast<uint8_t>(msg.axis_state);
  if (g == Generation::k06) {
    f.data[5] = msg.procedure_result;
    f.data[6] = msg.trajectory_done ? 1 : 0;
  } else {
    f.data[5] = msg.motor_error ? 1 : 0;
    f.data[6] = msg.encoder_error ? 1 : 0;
    f.data[7] = static_cast<uint8_t>((msg.controller_error ? 0x01 : 0) | (msg.trajectory_done ? 0x80 : 0));
  }
  return f;
}

hal::CanFrame encode(uint8_t node_id, const Version& msg) {
  hal::CanFrame f = make_frame(node_id, Cmd::kGetVersion, kResponseDlc);
  f.data = {msg.protocol_version, msg.hw_major, msg.hw_minor, msg.hw_variant,
            msg.fw_major, msg.fw_minor, msg.fw_revision, msg.fw_unreleased};
  return f;
}

hal::CanFrame encode(uint8_t node_id, const Estop&) { return make_frame(node_id, Cmd::kEstop, 0); }

hal::CanFrame encode(uint8_t node_id, const SetAxisState& msg) {
  hal::CanFrame f = make_frame(node_id, Cmd::kSetAxisState, kCommandDlc);
  put_u32_le(&f.data[0], static_cast<uint32_t>(msg.requested));
  return f;
}

hal::CanFrame encode(uint8_t node_id, const EncoderEstimates& msg) {
  hal::CanFrame f = make_frame(node_id, Cmd::kGetEncoderEstimates, kResponseDlc);
  put_f32_le(&f.data[0], msg.pos_turns);
  put_f32_le(&f.data[4], msg.vel_turns_per_s);
  return f;
}

hal::CanFrame encode(uint8_t node_id, const EncoderCount& msg) {
  hal::CanFrame f = make_frame(node_id, Cmd::kGetEncoderCount, kResponseDlc);
  put_i32_le(&f.data[0], msg.shadow_count);
  put_i32_le(&f.data[4], msg.count_in_cpr);
  return f;
}

hal::CanFrame encode(uint8_t node_id, const SetControllerMode& msg) {
  hal::CanFrame f = make_frame(node_id, Cmd::kSetControllerMode, kCommandDlc);
  put_u32_le(&f.data[0], static_cast<uint32_t>(msg.control_mode));
  put_u32_le(&f.data[4], static_cast<uint32_t>(msg.input_mode));
  return f;
}

hal::CanFrame encode(uint8_t node_id, const SetInputTorque& msg) {
  hal::CanFrame f = make_frame(node_id, Cmd::kSetInputTorque, kCommandDlc);
  put_f32_le(&f.data[0], msg.torque_nm);
  return f;
}

hal::CanFrame encode_request(uint8_t node_id, Cmd cmd, RequestForm form) {
  if (form == RequestForm::kZeroLength) return make_frame(node_id, cmd, 0);
  hal::CanFrame f = make_frame(node_id, cmd, kResponseDlc);
  f.remote = true;
  return f;
}

bool is_request(const hal::CanFrame& frame, uint8_t node_id, Cmd cmd, Generation g) {
  if (frame.extended || frame.id != frame_id(node_id, cmd) || !has_message(g, cmd)) return false;
  return frame.remote || (g == Generation::k06 && frame.dlc == 0);
}

Decoded<Heartbeat> decode_heartbeat(const hal::CanFrame& frame, uint8_t node_id, Generation g) {
  const DecodeError e = check(frame, node_id, Cmd::kHeartbeat, kResponseDlc);
  if (e != DecodeError::kNone) return decode_failure<Heartbeat>(e);
  if (frame.data[4] > kMaxAxisState) return decode_failure<Heartbeat>(DecodeError::kBadValue);
  Heartbeat hb;
  hb.axis_error = get_u32_le(&frame.data[0]);
  hb.axis_state = static_cast<AxisState>(frame.data[4]);
  if (g == Generation::k06) {
    if (frame.data[5] > kMaxProcedureResult || (frame.data[6] & 0xFEu) != 0 || frame.data[7] != 0) {
      return decode_failure<Heartbeat>(DecodeError::kBadValue);
    }
    hb.procedure_result = frame.data[5];
    hb.trajectory_done = (frame.data[6] & 1u) != 0;
  } else {
    if ((frame.data[5] & 0xFEu) != 0 || (frame.data[6] & 0xFEu) != 0 || (frame.data[7] & 0x7Eu) != 0) {
      return decode_failure<Heartbeat>(DecodeError::kBadValue);
    }
    hb.motor_error = (frame.data[5] & 1u) != 0;
    hb.encoder_error = (frame.data[6] & 1u) != 0;
    hb.controller_error = (frame.data[7] & 1u) != 0;
    hb.trajectory_done = (frame.data[7] & 0x80u) != 0;
  }
  return {hb, DecodeError::kNone};
}

Decoded<Version> decode_version(const hal::CanFrame& frame, uint8_t node_id) {
  const DecodeError e = check(frame, node_id, Cmd::kGetVersion, kResponseDlc);
  if (e != DecodeError::kNone) return decode_failure<Version>(e);
  const auto& d = frame.data;
  return {Version{d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7]}, DecodeError::kNone};
}

Decoded<Estop> decode_estop(const hal::CanFrame& frame, uint8_t node_id) {
  if (frame.extended || frame.id != frame_id(node_id, Cmd::kEstop)) {
    return decode_failure<Estop>(DecodeError::kWrongId);
  }
  if (frame.remote) return decode_failure<Estop>(DecodeError::kRemoteFrame);
  if (frame.dlc > hal::kCanMaxDlc) return decode_failure<Estop>(DecodeError::kWrongLength);
  return {Estop{}, DecodeError::kNone};
}

Decoded<SetAxisState> decode_set_axis_state(const hal::CanFrame& frame, uint8_t node_id) {
  const DecodeError e = check(frame, node_id, Cmd::kSetAxisState, 4);
  if (e != DecodeError::kNone) return decode_failure<SetAxisState>(e);
  const uint32_t state = get_u32_le(&frame.data[0]);
  if (state > kMaxAxisState) return decode_failure<SetAxisState>(DecodeError::kBadValue);
  return {SetAxisState{static_cast<AxisState>(state)}, DecodeError::kNone};
}

Decoded<EncoderEstimates> decode_encoder_estimates(const hal::CanFrame& frame, uint8_t node_id) {
  const DecodeError e = check(frame, node_id, Cmd::kGetEncoderEstimates, kResponseDlc);
  if (e != DecodeError::kNone) return decode_failure<EncoderEstimates>(e);
  const EncoderEstimates est{get_f32_le(&frame.data[0]), get_f32_le(&frame.data[4])};
  if (!std::isfinite(est.pos_turns) || !std::isfinite(est.vel_turns_per_s)) {
    return decode_failure<EncoderEstimates>(DecodeError::kNonFinite);
  }
  return {est, DecodeError::kNone};
}

Decoded<EncoderCount> decode_encoder_count(const hal::CanFrame& frame, uint8_t node_id) {
  const DecodeError e = check(frame, node_id, Cmd::kGetEncoderCount, kResponseDlc);
  if (e != DecodeError::kNone) return decode_failure<EncoderCount>(e);
  return {EncoderCount{get_i32_le(&frame.data[0]), get_i32_le(&frame.data[4])}, DecodeError::kNone};
}

Decoded<SetControllerMode> decode_set_controller_mode(const hal::CanFrame& frame, uint8_t node_id) {
  const DecodeError e = check(frame, node_id, Cmd::kSetControllerMode, 8);
  if (e != DecodeError::kNone) return decode_failure<SetControllerMode>(e);
  const uint32_t control = get_u32_le(&frame.data[0]);
  const uint32_t input = get_u32_le(&frame.data[4]);
  if (control > kMaxControlMode || input > kMaxInputMode) {
    return decode_failure<SetControllerMode>(DecodeError::kBadValue);
  }
  return {SetControllerMode{static_cast<ControlMode>(control), static_cast<InputMode>(input)},
          DecodeError::kNone};
}

Decoded<SetInputTorque> decode_set_input_torque(const hal::CanFrame& frame, uint8_t node_id) {
  const DecodeError e = check(frame, node_id, Cmd::kSetInputTorque, 4);
  if (e != DecodeError::kNone) return decode_failure<SetInputTorque>(e);
  const float torque = get_f32_le(&frame.data[0]);
  if (!std::isfinite(torque)) return decode_failure<SetInputTorque>(DecodeError::kNonFinite);
  return {SetInputTorque{torque}, DecodeError::kNone};
}

}  // namespace twip::protocol::odrive
