#include "platform/linux/teleop/status_line.hpp"

#include <cstdio>

#include "firmware/protocol/telemetry_frames.hpp"
#include "firmware/protocol/trace_frames.hpp"
#include "sim_host/report/run_log.hpp"

namespace twip::platform {

namespace {

std::string field(const std::optional<float>& v, const char* unit) {
  if (!v) return std::string("--") + unit;
  char b[32];
  std::snprintf(b, sizeof b, "%+.3f%s", static_cast<double>(*v), unit);
  return b;
}

}  // namespace

bool StatusLine::accept(const hal::CanFrame& frame) {
  if (const auto s = protocol::decode_telemetry_state(frame); s.ok()) {
    mode_ = s.value.mode;
    tilt_rad_ = s.value.theta_b_rad;
    slope_rad_ = s.value.alpha_hat_rad;
    if (s.value.fault != FaultCode::kNone) last_fault_ = s.value.fault;
    return true;
  }
  if (const auto st = protocol::decode_telemetry_status(frame); st.ok()) {
    yaw_rate_radps_ = st.value.yaw_rate_radps;
    arm_ready_ = st.value.arm_ready;
    tracking_hold_ = st.value.tracking_hold;
    heading_rad_ = st.value.heading_rad;
    return true;
  }
  if (const auto p = protocol::decode_trace_position(frame); p.ok()) {
    speed_mps_ = p.value.vel_mps;
    return true;
  }
  return false;
}

std::string StatusLine::format(const protocol::DriveCommand& sending) const {
  char b[360];
  std::snprintf(b, sizeof b,
                "mode %s%s%s | speed %s (cmd %+.2f) | yaw rate %s (cmd %+.2f) | heading %s | tilt %s | slope %s | "
                "last fault %u | sending %s",
                mode_ ? sim::mode_name(*mode_) : "--", arm_ready() ? " (ready)" : "",
                tracking_hold() ? " (hold: could not follow, disarm)" : "", field(speed_mps_, " m/s").c_str(),
                static_cast<double>(sending.speed_mps), field(yaw_rate_radps_, " rad/s").c_str(),
                static_cast<double>(sending.yaw_rate_radps), field(heading_rad_, " rad").c_str(),
                field(tilt_rad_, " rad").c_str(), field(slope_rad_, " rad").c_str(),
                static_cast<unsigned>(last_fault_), protocol::to_string(sending.request));
  return b;
}

}  // namespace twip::platform
