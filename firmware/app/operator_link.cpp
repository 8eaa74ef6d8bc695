#include "firmware/app/operator_link.hpp"

#include <cmath>

#include "firmware/loop/param_checks.hpp"
#include "firmware/protocol/drive_command.hpp"

namespace twip::app {

namespace {

// The frame's request byte and ModeRequest share their values (firmware/loop/command.hpp).
ModeRequest to_mode_request(protocol::OperatorRequest r) {
  switch (r) {
    case protocol::OperatorRequest::kNone: return ModeRequest::kNone;
    case protocol::OperatorRequest::kArm: return ModeRequest::kArm;
    case protocol::OperatorRequest::kDisarm: return ModeRequest::kDisarm;
    case protocol::OperatorRequest::kEstop: return ModeRequest::kEstop;
    case protocol::OperatorRequest::kReset: return ModeRequest::kReset;
  }
  return ModeRequest::kEstop;  // unreachable: the decoder rejects undefined requests
}

}  // namespace

const char* OperatorLink::Params::validate() const {
  if (!positive_finite(dt_s)) return "dt_s";
  if (!(timeout_s >= dt_s) || !(timeout_s <= 60.0f)) return "timeout_s";
  return nullptr;
}

OperatorLink::OperatorLink(const Params& params)
    : params_(params),
      timeout_ticks_(params.validate() == nullptr
                         ? static_cast<uint32_t>(std::lround(params.timeout_s / params.dt_s))
                         : 0u) {}

void OperatorLink::reset() {
  counters_ = {};
  request_ = ModeRequest::kNone;
  speed_mps_ = 0.0f;
  yaw_rate_radps_ = 0.0f;
  last_counter_ = 0;
  seen_ = false;
  pending_ = false;
  age_ticks_ = 0;
}

void OperatorLink::accept(const hal::CanFrame& frame) {
  const auto d = protocol::decode_drive_command(frame);
  switch (d.error) {
    case protocol::DecodeError::kNone: break;
    case protocol::DecodeError::kBadChecksum: ++counters_.bad_checksum; return;
    case protocol::DecodeError::kOutOfRange: ++counters_.out_of_range; return;
    default: ++counters_.bad_format; return;
  }
  const uint8_t counter = d.value.counter;
  if (fresh() || pending_) {
    const uint8_t expected = static_cast<uint8_t>((last_counter_ + 1u) % protocol::kDriveCounterModulo);
    if (counter == last_counter_) {
      ++counters_.repeated_counter;
      return;
    }
    if (counter != expected) {
      ++counters_.skipped_counter;
      last_counter_ = counter;  // the sequence restarts here
      return;
    }
  }
  last_counter_ = counter;
  request_ = to_mode_request(d.value.request);
  speed_mps_ = d.value.speed_mps;
  yaw_rate_radps_ = d.value.yaw_rate_radps;
  seen_ = true;
  pending_ = true;
  ++counters_.applied;
}

Command OperatorLink::command(const Command& configured) {
  Command c = configured;
  c.request = request_;
  c.remote_fresh = pending_;
  c.remote_speed_mps = speed_mps_;
  c.remote_yaw_rate_radps = yaw_rate_radps_;
  if (pending_) {
    age_ticks_ = 0;
    pending_ = false;
  } else if (age_ticks_ < UINT32_MAX) {
    ++age_ticks_;
  }
  return c;
}

}  // namespace twip::app
