#include "firmware/protocol/param_frames.hpp"

#include <cmath>

#include "firmware/protocol/byte_codec.hpp"
#include "firmware/protocol/can_id_map.hpp"

namespace twip::protocol {
namespace {

constexpr uint8_t kParamDlc = 8;

bool valid_op(uint8_t b) { return b >= 1 && b <= kMaxParamOp; }

// Ops that name a field by index; the others carry index 0.
bool has_index(ParamOp op) { return op == ParamOp::kGet || op == ParamOp::kSet; }

hal::CanFrame make_frame(uint32_t id, uint8_t byte0, uint8_t seq, uint16_t index, float value) {
  hal::CanFrame f;
  f.id = id;
  f.dlc = kParamDlc;
  f.data[0] = byte0;
  f.data[1] = seq;
  put_u16_le(&f.data[2], index);
  put_f32_le(&f.data[4], value);
  return f;
}

}  // namespace

const char* to_string(ParamOp op) {
  switch (op) {
    case ParamOp::kInfo: return "info";
    case ParamOp::kGet: return "get";
    case ParamOp::kSet: return "set";
    case ParamOp::kCommit: return "commit";
    case ParamOp::kSave: return "save";
    case ParamOp::kReset: return "reset";
  }
  return "unknown op";
}

const char* to_string(ParamReason reason) {
  switch (reason) {
    case ParamReason::kOk: return "ok";
    case ParamReason::kUnknownIndex: return "no parameter has this index";
    case ParamReason::kNotFinite: return "not a finite number";
    case ParamReason::kOutOfRange: return "out of range";
    case ParamReason::kNotInteger: return "not a whole number";
    case ParamReason::kNotASign: return "not -1 or +1";
    case ParamReason::kNotInStandby: return "not in STANDBY";
    case ParamReason::kConfigInvalid: return "the whole configuration fails its check";
    case ParamReason::kStoreFailed: return "the parameter store could not write a copy";
    case ParamReason::kBadOp: return "unknown or malformed request";
  }
  return "unknown reason";
}

hal::CanFrame encode_param_request(const ParamRequest& r) {
  return make_frame(kParamRequestId, static_cast<uint8_t>(r.op), r.seq, r.index, r.value);
}

Decoded<ParamRequest> decode_param_request(const hal::CanFrame& frame) {
  if (const DecodeError e = check_fixed_frame(frame, kParamRequestId, kParamDlc); e != DecodeError::kNone)
    return decode_failure<ParamRequest>(e);
  ParamRequest r;
  r.seq = frame.data[1];
  r.index = get_u16_le(&frame.data[2]);
  const uint32_t value_bits = get_u32_le(&frame.data[4]);
  if (!valid_op(frame.data[0])) return {ParamRequest{ParamOp::kInfo, r.seq, 0, 0.0f}, DecodeError::kBadValue};
  r.op = static_cast<ParamOp>(frame.data[0]);
  const bool unused_clear = (has_index(r.op) || r.index == 0) && (r.op == ParamOp::kSet || value_bits == 0);
  if (!unused_clear) return {ParamRequest{r.op, r.seq, 0, 0.0f}, DecodeError::kBadValue};
  r.value = get_f32_le(&frame.data[4]);
  if (!std::isfinite(r.value)) return {ParamRequest{r.op, r.seq, r.index, 0.0f}, DecodeError::kNonFinite};
  return {r, DecodeError::kNone};
}

hal::CanFrame encode_param_response(const ParamResponse& r) {
  const auto byte0 = static_cast<uint8_t>(static_cast<uint8_t>(r.op) | (static_cast<uint8_t>(r.reason) << 4));
  return make_frame(kParamResponseId, byte0, r.seq, r.index, r.value);
}

Decoded<ParamResponse> decode_param_response(const hal::CanFrame& frame) {
  if (const DecodeError e = check_fixed_frame(frame, kParamResponseId, kParamDlc); e != DecodeError::kNone)
    return decode_failure<ParamResponse>(e);
  const uint8_t op = frame.data[0] & 0x0Fu;
  const uint8_t reason = frame.data[0] >> 4;
  if (!valid_op(op) || reason > kMaxParamReason) return decode_failure<ParamResponse>(DecodeError::kBadValue);
  ParamResponse r;
  r.op = static_cast<ParamOp>(op);
  r.reason = static_cast<ParamReason>(reason);
  r.seq = frame.data[1];
  r.index = get_u16_le(&frame.data[2]);
  r.value = get_f32_le(&frame.data[4]);
  if (!std::isfinite(r.value)) return decode_failure<ParamResponse>(DecodeError::kNonFinite);
  return {r, DecodeError::kNone};
}

}  // namespace twip::protocol
