#include "sim_host/sil/run_failure_monitor.hpp"

#include <cmath>
#include <limits>

#include "sim_host/plant/terrain.hpp"

namespace twip::sim {

const char* RunFailureMonitor::Params::validate() const {
  auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  if (!positive(max_speed_mps)) return "max_speed_mps";
  if (!positive(max_pos_err_m)) return "max_pos_err_m";
  if (!positive(max_vel_err_mps)) return "max_vel_err_mps";
  if (!(hold_s >= 0.0) || !std::isfinite(hold_s)) return "hold_s";
  if (!positive(tick_s)) return "tick_s";
  return nullptr;
}

RunFailureMonitor::RunFailureMonitor(const Params& params, const TerrainSpec& terrain)
    : p_(params),
      x_min_m_(-std::numeric_limits<double>::infinity()),
      x_max_m_(std::numeric_limits<double>::infinity()),
      hold_ticks_(std::lround(params.hold_s / params.tick_s)) {
  if (terrain.kind == TerrainKind::kHarmonic) {
    x_min_m_ = kHarmonicCheckMin_m;
    x_max_m_ = kHarmonicCheckMax_m;
  } else if (terrain.kind == TerrainKind::kPiecewise && !terrain.points.empty()) {
    x_min_m_ = terrain.points.front().first;
    x_max_m_ = terrain.points.back().first;
  }
}

const RunFailure& RunFailureMonitor::update(double t_s, double x_m, double pos_m, double pos_ref_m,
                                            double vel_mps, double vel_ref_mps, bool tracking_hold) {
  if (x_m < x_min_m_ || x_m > x_max_m_) failure_.left_ground = true;
  if (tracking_hold && !failure_.stopped) {
    failure_.stopped = true;
    failure_.stopped_t_s = t_s;
  }
  if (failure_.ran_away) return failure_;
  auto count = [](bool excess, long& ticks) { ticks = excess ? ticks + 1 : 0; };
  count(std::fabs(vel_mps) > p_.max_speed_mps, speed_ticks_);
  count(std::fabs(vel_mps - vel_ref_mps) > p_.max_vel_err_mps, vel_ticks_);
  count(std::fabs(pos_m - pos_ref_m) > p_.max_pos_err_m, pos_ticks_);
  using Cause = RunFailure::Cause;
  const Cause cause = speed_ticks_ > hold_ticks_ ? Cause::kSpeed
                      : vel_ticks_ > hold_ticks_ ? Cause::kVelocityError
                      : pos_ticks_ > hold_ticks_ ? Cause::kPositionError
                                                 : Cause::kNone;
  if (cause != Cause::kNone) {
    failure_.ran_away = true;
    failure_.ran_away_t_s = t_s;
    failure_.cause = cause;
  }
  return failure_;
}

const char* cause_name(RunFailure::Cause cause) {
  switch (cause) {
    case RunFailure::Cause::kNone: return "";
    case RunFailure::Cause::kSpeed: return "speed";
    case RunFailure::Cause::kVelocityError: return "velocity-error";
    case RunFailure::Cause::kPositionError: return "position-error";
  }
  return "";
}

std::string_view failure_name(const RunFailure& f) {
  if (f.left_ground) return "left-ground";
  if (f.ran_away) return "ran-away";
  if (f.stopped) return "stopped";
  return "none";
}

}  // namespace twip::sim
