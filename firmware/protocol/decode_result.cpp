#include "firmware/protocol/decode_result.hpp"

namespace twip::protocol {

const char* to_string(DecodeError error) {
  switch (error) {
    case DecodeError::kNone: return "ok";
    case DecodeError::kWrongId: return "wrong id";
    case DecodeError::kWrongLength: return "wrong length";
    case DecodeError::kRemoteFrame: return "remote frame";
    case DecodeError::kNonFinite: return "non-finite value";
    case DecodeError::kBadValue: return "undefined enum value";
    case DecodeError::kBadChecksum: return "bad checksum";
    case DecodeError::kOutOfRange: return "value out of range";
  }
  return "unknown error";
}

DecodeError check_fixed_frame(const hal::CanFrame& f, uint32_t id, uint8_t dlc) {
  if (f.extended || f.id != id) return DecodeError::kWrongId;
  if (f.remote) return DecodeError::kRemoteFrame;
  if (f.dlc != dlc) return DecodeError::kWrongLength;
  return DecodeError::kNone;
}

}  // namespace twip::protocol
