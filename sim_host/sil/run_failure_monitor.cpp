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
                                            double vel_mps, double vel_ref_mps) {
  if (x_m < x_min_m_ || x_m > x_max_m_) failure_.left_ground = true;
  if (failure_.ran_away) return failure_;
  const bool excess = std::fabs(vel_mps) > p_.max_speed_mps || std::fabs(pos_m - pos_ref_m) > p_.max_pos_err_m ||
                      std::fabs(vel_mps - vel_ref_mps) > p_.max_vel_err_mps;
  excess_ticks_ = excess ? excess_ticks_ + 1 : 0;
  if (excess_ticks_ > hold_ticks_) {
    failure_.ran_away = true;
    failure_.ran_away_t_s = t_s;
  }
  return failure_;
}

std::string_view failure_name(const RunFailure& f) {
  if (f.left_ground) return "left-ground";
  if (f.ran_away) return "ran-away";
  return "none";
}

}  // namespace twip::sim
