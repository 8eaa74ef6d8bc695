#include "sim_host/report/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace twip::sim {

const char* MetricsAccumulator::Params::validate() const {
  if (!(start_window_s >= 0.0) || !std::isfinite(start_window_s)) return "start_window_s";
  if (!(tick_s > 0.0) || !std::isfinite(tick_s)) return "tick_s";
  if (!(planar_budget_nm > 0.0) || !std::isfinite(planar_budget_nm)) return "planar_budget_nm";
  return nullptr;
}

void MetricsAccumulator::add(const RunLogRow& row) {
  ++rows_;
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
