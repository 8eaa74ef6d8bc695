// The parameter protocol (0x130 request, 0x131 response). Properties: an accepted frame
// re-encodes to the very frame and decodes to the same value; an accepted request's op is
// one the protocol defines, with zero unused fields and a finite value; a request refused
// for its op or value still carries the frame's seq, so the refusal can be answered.
#include <bit>
#include <cmath>

#include "firmware/protocol/param_frames.hpp"
#include "fuzz_input.hpp"

using namespace twip;
using namespace twip::protocol;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::FuzzInput in(data, size);
  const hal::CanFrame f = in.frame();
  const auto r = decode_param_request(f);
  if (r.ok()) {
    const auto op = static_cast<uint8_t>(r.value.op);
    TWIP_FUZZ_CHECK(op >= 1 && op <= kMaxParamOp);
    TWIP_FUZZ_CHECK(std::isfinite(r.value.value));
    if (r.value.op != ParamOp::kSet) TWIP_FUZZ_CHECK(std::bit_cast<uint32_t>(r.value.value) == 0);
    TWIP_FUZZ_CHECK(encode_param_request(r.value) == f);
    const auto again = decode_param_request(encode_param_request(r.value));
    TWIP_FUZZ_CHECK(again.ok() && again.value.op == r.value.op && again.value.seq == r.value.seq &&
                    again.value.index == r.value.index &&
                    std::bit_cast<uint32_t>(again.value.value) == std::bit_cast<uint32_t>(r.value.value));
  } else if (r.error == DecodeError::kBadValue || r.error == DecodeError::kNonFinite) {
    TWIP_FUZZ_CHECK(f.dlc == 8 && r.value.seq == f.data[1]);
  }
  const auto s = decode_param_response(f);
  if (s.ok()) {
    TWIP_FUZZ_CHECK(std::isfinite(s.value.value));
    TWIP_FUZZ_CHECK(static_cast<uint8_t>(s.value.reason) <= kMaxParamReason);
    TWIP_FUZZ_CHECK(encode_param_response(s.value) == f);
  }
  return 0;
}
