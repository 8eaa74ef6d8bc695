#pragma once
// The parameter protocol (issue 13): a host reads and writes the firmware's parameter table
// (firmware/config/param_table.hpp; a field's index is its row there) over two 8-byte frames,
// little-endian:
//   0x130 request  (host -> firmware): 0 op, 1 seq, 2-3 index (uint16), 4-7 value (float32)
//   0x131 response (firmware -> host): 0 op (bits 0-3) | reason (bits 4-7), 1 seq, 2-3 index,
//                                      4-7 value (float32)
// The response echoes the request's op and seq; the host matches answers by seq. Ops:
//   info   index 0, value 0      -> index = the table's field count, value = table_schema()
//                                   (a whole number 1..65535): a host with another table refuses it;
//                                   starts a session: fields staged and never committed are dropped
//   get    index N, value 0      -> value = field N's running value
//   set    index N, value V      -> V checked against field N alone and staged (not running yet);
//                                   refused: every staged field is dropped
//   commit index 0, value 0      -> the staged fields checked as a whole (config::validate()) and
//                                   made the running set; refused: the staged fields are dropped
//   save   index 0, value 0      -> the running set written to the parameter store
//   reset  index 0, value 0      -> the running set becomes the compiled-in defaults (not saved)
// Reason 0 is success; any other value says why the request changed nothing. Index and value
// of a refusal: the field asked for (for commit's kConfigInvalid: the field validate() named,
// kNoField when it named a derived part) and that field's running value (0 when no field).
// A request whose unused index or value is not zero, or whose op is unknown, is refused with
// kBadOp; a NaN or infinite value with kNotFinite (the decoder's kNonFinite).

#include <cstdint>

#include "firmware/protocol/decode_result.hpp"
#include "hal/can_frame.hpp"

namespace twip::protocol {

enum class ParamOp : uint8_t {
  kInfo = 1,
  kGet = 2,
  kSet = 3,
  kCommit = 4,
  kSave = 5,
  kReset = 6,
};
inline constexpr uint8_t kMaxParamOp = static_cast<uint8_t>(ParamOp::kReset);

enum class ParamReason : uint8_t {
  kOk = 0,
  kUnknownIndex = 1,   // no field has this index
  kNotFinite = 2,      // NaN or infinite
  kOutOfRange = 3,     // outside the field's [min, max]
  kNotInteger = 4,     // an integer, choice or sign field given a fraction
  kNotASign = 5,       // a sign field given anything but -1 or +1
  kNotInStandby = 6,   // set, commit, save and reset only in STANDBY (torque off)
  kConfigInvalid = 7,  // commit: the whole staged config failed validate() (index: the field it named)
  kStoreFailed = 8,    // save: the store could not write a copy (the previous copy is kept)
  kBadOp = 9,          // unknown op, or a non-zero unused index or value
};
inline constexpr uint8_t kMaxParamReason = static_cast<uint8_t>(ParamReason::kBadOp);
inline constexpr uint16_t kNoField = 0xFFFF;  // a kConfigInvalid answer naming no single field

const char* to_string(ParamOp op);
const char* to_string(ParamReason reason);

struct ParamRequest {
  ParamOp op = ParamOp::kInfo;
  uint8_t seq = 0;
  uint16_t index = 0;
  float value = 0.0f;
};

struct ParamResponse {
  ParamOp op = ParamOp::kInfo;
  ParamReason reason = ParamReason::kOk;
  uint8_t seq = 0;
  uint16_t index = 0;
  float value = 0.0f;
};

hal::CanFrame encode_param_request(const ParamRequest& request);
// On kBadValue (op or unused fields) and kNonFinite the frame is answerable: value.seq holds
// byte 1 and value.op the op when it is one (else kInfo), for a refusal that echoes them.
Decoded<ParamRequest> decode_param_request(const hal::CanFrame& frame);

hal::CanFrame encode_param_response(const ParamResponse& response);
Decoded<ParamResponse> decode_param_response(const hal::CanFrame& frame);

}  // namespace twip::protocol
