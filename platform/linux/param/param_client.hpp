#pragma once
// ParamClient: the host's end of the parameter protocol (firmware/protocol/param_frames.hpp)
// on any CAN backend: one request at a time, its answer matched by seq and op; other frames
// on the bus (telemetry) are skipped.
//
//   twip::platform::ParamClient client{*bus, 1000};
//   const auto r = client.request(ParamOp::kGet, 3);  // throws ParamTimeout without an answer

#include <cstdint>
#include <stdexcept>
#include <string>

#include "firmware/protocol/param_frames.hpp"
#include "platform/linux/can_backend.hpp"

namespace twip::platform {

class ParamTimeout : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ParamClient {
 public:
  ParamClient(CanBackend& bus, uint32_t timeout_ms) : bus_(bus), timeout_ms_(timeout_ms) {}

  // Sends one request and waits up to the timeout for its answer (refusals included). Throws
  // ParamTimeout (one line) without one, std::runtime_error when the bus fails.
  protocol::ParamResponse request(protocol::ParamOp op, uint16_t index = 0, float value = 0.0f);

  uint32_t skipped_frames() const { return skipped_; }  // frames that were not our answer

 private:
  CanBackend& bus_;
  uint32_t timeout_ms_;
  uint8_t seq_ = 0;
  uint32_t skipped_ = 0;
};

}  // namespace twip::platform
