#include "firmware/supervisor/runaway_monitor.hpp"

#include <cmath>

#include "firmware/loop/param_checks.hpp"

namespace twip {

const char* RunawayMonitor::Params::validate() const {
  if (!positive_finite(dt_s)) return "dt_s";
  if (!positive_finite(max_speed_mps)) return "max_speed_mps";
  if (!non_negative_finite(speed_time_s)) return "speed_time_s";
  if (!positive_finite(max_speed_error_mps)) return "max_speed_error_mps";
  if (!non_negative_finite(speed_error_time_s)) return "speed_error_time_s";
  if (!positive_finite(max_position_error_m)) return "max_position_error_m";
  if (!non_negative_finite(position_error_time_s)) return "position_error_time_s";
  if (!positive_finite(max_attitude_disagreement_rad)) return "max_attitude_disagreement_rad";
  if (!non_negative_finite(attitude_time_s)) return "attitude_time_s";
  if (!non_negative_finite(filter_s)) return "filter_s";
  if (!non_negative_finite(hold_max_disagreement_rad) || hold_max_disagreement_rad > max_attitude_disagreement_rad)
    return "hold_max_disagreement_rad";
  return nullptr;
}

namespace {

uint32_t to_ticks(float duration_s, float dt_s) {
  return static_cast<uint32_t>(std::lround(duration_s / dt_s));
}

}  // namespace

RunawayMonitor::RunawayMonitor(const Params& params)
    : p_(params),
      speed_limit_ticks_(to_ticks(params.speed_time_s, params.dt_s)),
      speed_error_limit_ticks_(to_ticks(params.speed_error_time_s, params.dt_s)),
      position_error_limit_ticks_(to_ticks(params.position_error_time_s, params.dt_s)),
      attitude_limit_ticks_(to_ticks(params.attitude_time_s, params.dt_s)) {}

void RunawayMonitor::reset() {
  speed_ticks_ = 0;
  speed_error_ticks_ = 0;
  position_error_ticks_ = 0;
  attitude_ticks_ = 0;
  disagreement_lp_rad_ = 0.0f;
  cause_ = RunawayCause::kNone;
  hold_cause_ = RunawayCause::kNone;
}

// A condition trips on the tick it has held for limit_ticks ticks in a row.
bool RunawayMonitor::held(bool condition, uint32_t& ticks, uint32_t limit_ticks) {
  ticks = condition ? (ticks == UINT32_MAX ? ticks : ticks + 1u) : 0u;
  return condition && ticks >= limit_ticks;
}

RunawayCheck RunawayMonitor::update(const Input& in) {
  const float dt = p_.dt_s;
  if (in.accel_valid && std::isfinite(in.accel_theta_rad) && std::isfinite(in.theta_b_rad)) {
    disagreement_lp_rad_ += dt / (p_.filter_s + dt) * ((in.theta_b_rad - in.accel_theta_rad) - disagreement_lp_rad_);
  }
  // A non-finite input compares false everywhere; the supervisor faults on it first.
  const bool speed = held(std::fabs(in.vel_mps) > p_.max_speed_mps, speed_ticks_, speed_limit_ticks_);
  const bool speed_error = held(std::fabs(in.vel_mps - in.vel_ref_mps) > p_.max_speed_error_mps, speed_error_ticks_,
                                speed_error_limit_ticks_);
  const bool position_error =
      held(std::fabs(in.pos_err_m) > p_.max_position_error_m, position_error_ticks_, position_error_limit_ticks_);
  const bool attitude = held(std::fabs(disagreement_lp_rad_) > p_.max_attitude_disagreement_rad, attitude_ticks_,
                             attitude_limit_ticks_);
  RunawayCheck check;
  if (cause_ == RunawayCause::kNone) {
    if (speed) cause_ = RunawayCause::kSpeed;
    else if (speed_error) cause_ = RunawayCause::kSpeedError;
    else if (position_error) cause_ = RunawayCause::kPositionError;
    else if (attitude) cause_ = RunawayCause::kAttitude;
    const bool tracking = cause_ == RunawayCause::kSpeedError || cause_ == RunawayCause::kPositionError;
    if (tracking && hold_cause_ == RunawayCause::kNone &&
        std::fabs(disagreement_lp_rad_) < p_.hold_max_disagreement_rad) {
      // The controlled stop: the reference is re-anchored at rest, so the tracking errors start afresh.
      hold_cause_ = cause_;
      cause_ = RunawayCause::kNone;
      speed_error_ticks_ = 0;
      position_error_ticks_ = 0;
      check.hold_began = true;
    }
  }
  check.cause = cause_;
  check.hold_cause = hold_cause_;
  check.attitude_disagreement_rad = disagreement_lp_rad_;
  return check;
}

}  // namespace twip
