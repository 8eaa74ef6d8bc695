#include "sim_host/report/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace twip::sim {

const char* MetricsAccumulator::Params::validate() const {
  if (!(start_window_s >= 0.0) || !std::isfinite(start_window_s)) return "start_window_s";
  if (!(tick_s > 0.0) || !std::isfinite(tick_s)) return "tick_s";
  if (!(planar_budget_nm > 0.0) || !std::isfinite(planar_budget_nm)) return "planar_budget_nm";
  for (double a : segment_slopes_rad)
    if (!std::isfinite(a)) return "segment_slopes_rad";
  if (!(settle_tolerance_rad > 0.0) || !std::isfinite(settle_tolerance_rad)) return "settle_tolerance_rad";
  return nullptr;
}

std::vector<double> MetricsAccumulator::segment_slopes(const TerrainSpec& terrain) {
  std::vector<double> slopes;
  if (terrain.kind != TerrainKind::kPiecewise) return slopes;
  for (std::size_t i = 1; i < terrain.points.size(); ++i) {
    const auto& [x0, z0] = terrain.points[i - 1];
    const auto& [x1, z1] = terrain.points[i];
    slopes.push_back(std::atan2(z1 - z0, x1 - x0));
  }
  return slopes;
}

void MetricsAccumulator::track_slope(const RunLogRow& row) {
  const bool balancing = row.mode == mode_name(Mode::kBalance);
  const bool unsaturated = std::fabs(row.tau_applied_nm) < p_.planar_budget_nm * (1.0 - 1e-6);
  const bool unchanged = have_last_alpha_hat_ && row.alpha_hat_rad == last_alpha_hat_;
  held_rows_ = balancing && unsaturated ? (unchanged ? held_rows_ + 1 : 1) : 0;
  max_held_rows_ = std::max(max_held_rows_, held_rows_);
  have_last_alpha_hat_ = true;
  last_alpha_hat_ = row.alpha_hat_rad;
  last_t_s_ = row.t_s;

  const std::vector<double>& slopes = p_.segment_slopes_rad;
  if (slopes.empty()) return;
  // Which segment: on a line the path's alpha equals that segment's slope exactly (up to
  // rounding); on a convex corner's arc it lies between two, and the wheel is on neither.
  auto on = [&](int i) { return i >= 0 && i < static_cast<int>(slopes.size()) && std::fabs(row.alpha_rad - slopes[static_cast<std::size_t>(i)]) < 1e-9; };
  int entered = -1;
  if (segment_ < 0) {
    for (int i = 0; i < static_cast<int>(slopes.size()); ++i)
      if (on(i)) {
        segment_ = i;
        break;
      }
  } else if (on(segment_ + 1)) {
    entered = segment_ + 1;
  } else if (on(segment_ - 1)) {
    entered = segment_ - 1;
  }
  if (entered >= 0) {
    if (settling_) settle_max_s_ = std::max(settle_max_s_, row.t_s - settle_start_s_);
    segment_ = entered;
    settling_ = true;
    any_corner_ = true;
    settle_start_s_ = row.t_s;
  }
  if (settling_ && std::fabs(row.alpha_hat_rad - row.alpha_rad) <= p_.settle_tolerance_rad) {
    settle_max_s_ = std::max(settle_max_s_, row.t_s - settle_start_s_);
    settling_ = false;
  }
}

void MetricsAccumulator::add(const RunLogRow& row) {
  ++rows_;
  track_slope(row);
  if (row.failure == "ran-away") ran_away_ = true;
  if (row.failure == "left-ground") left_ground_ = true;
  if (row.failure == "stopped") stopped_ = true;
  max_tilt_ = std::max(max_tilt_, std::fabs(row.theta_b_rad));
  // Half a tick of slack: t is k * tick_s in floating point.
  if (row.t_s + 0.5 * p_.tick_s < p_.start_window_s) {
    last_tau_ = row.tau_applied_nm;
    return;
  }
  const double pos = row.pos_m - row.pos_ref_m;
  const double vel = row.vel_mps - row.vel_ref_mps;
  const double slope = row.alpha_hat_rad - row.alpha_rad;
  const double tau = row.tau_applied_nm;
  sum_pos2_ += pos * pos;
  max_pos_ = std::max(max_pos_, std::fabs(pos));
  sum_vel2_ += vel * vel;
  max_vel_ = std::max(max_vel_, std::fabs(vel));
  sum_tau2_ += tau * tau;
  tv_ += std::fabs(tau - last_tau_);
  last_tau_ = tau;
  sum_slope2_ += slope * slope;
  if (std::fabs(tau) >= p_.planar_budget_nm * (1.0 - 1e-6)) ++saturated_rows_;
  ++window_rows_;
}

RunMetrics MetricsAccumulator::finish(const std::string& scenario, const std::string& controller, bool fell) const {
  RunMetrics m;
  m.scenario = scenario;
  m.controller = controller;
  m.fell = fell;
  m.duration_s = static_cast<double>(rows_) * p_.tick_s;
  m.max_abs_tilt_rad = max_tilt_;
  m.ran_away = ran_away_;
  m.left_ground = left_ground_;
  m.stopped = stopped_;
  m.slope_hold_max_s = static_cast<double>(max_held_rows_) * p_.tick_s;
  if (!p_.segment_slopes_rad.empty())
    m.slope_settle_max_s = any_corner_ ? std::max(settle_max_s_, settling_ ? last_t_s_ - settle_start_s_ : 0.0) : 0.0;
  if (window_rows_ == 0) return m;
  const double n = static_cast<double>(window_rows_);
  m.window_s = n * p_.tick_s;
  m.rms_pos_err_m = std::sqrt(sum_pos2_ / n);
  m.max_pos_err_m = max_pos_;
  m.rms_vel_err_mps = std::sqrt(sum_vel2_ / n);
  m.max_vel_err_mps = max_vel_;
  m.rms_torque_nm = std::sqrt(sum_tau2_ / n);
  m.torque_tv_nmps = tv_ / (n * p_.tick_s);
  m.sat_fraction = static_cast<double>(saturated_rows_) / n;
  m.rms_slope_err_rad = std::sqrt(sum_slope2_ / n);
  return m;
}

}  // namespace twip::sim
