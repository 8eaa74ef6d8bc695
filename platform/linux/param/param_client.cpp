#include "platform/linux/param/param_client.hpp"

#include <chrono>

#include "firmware/protocol/can_id_map.hpp"

namespace twip::platform {

protocol::ParamResponse ParamClient::request(protocol::ParamOp op, uint16_t index, float value) {
  seq_ = static_cast<uint8_t>(seq_ + 1u);
  const uint8_t seq = seq_;
  if (bus_.send(protocol::encode_param_request({op, seq, index, value})) != hal::CanResult::kOk)
    throw std::runtime_error("cannot send on " + bus_.describe());
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(timeout_ms_);
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::microseconds>(deadline - Clock::now()).count();
    if (left <= 0) break;
    hal::CanFrame f;
    const hal::CanResult got = bus_.receive(f, static_cast<uint32_t>(left));
    if (got == hal::CanResult::kTimeout) break;
    if (got != hal::CanResult::kOk) throw std::runtime_error("the bus failed (" + bus_.describe() + ")");
    if (f.extended || f.id != protocol::kParamResponseId) {
      ++skipped_;
      continue;
    }
    const auto d = protocol::decode_param_response(f);
    if (!d.ok() || d.value.seq != seq || d.value.op != op) {
      ++skipped_;  // a stale answer, or not one of ours
      continue;
    }
    return d.value;
  }
  throw ParamTimeout(std::string("no answer to ") + protocol::to_string(op) + " within " + std::to_string(timeout_ms_) +
                     " ms on " + bus_.describe() + " (is the firmware running and the bus relayed?)");
}

}  // namespace twip::platform
