#include "firmware/estimation/slope_ekf.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "firmware/loop/param_checks.hpp"
#include "firmware/loop/ticks.hpp"

namespace twip {

const char* SlopeEkf::Params::validate(const RobotParams& robot) const {
  if (robot.validate() != nullptr) return "robot";
  if (model != SlopeObservationModel::kWheelTorque && model != SlopeObservationModel::kPaperBody &&
      model != SlopeObservationModel::kTorqueFree)
    return "model";
  if (!positive_finite(dt_s)) return "dt_s";
  const uint32_t window_ticks = ticks_of(window_s, dt_s);
  if (window_ticks == 0 || window_ticks > 10000 || !whole_ticks(window_s, dt_s)) return "window_s";
  if (!non_negative_finite(process_noise_rad2ps)) return "process_noise_rad2ps";
  if (!non_negative_finite(process_noise_rad2pm)) return "process_noise_rad2pm";
  if (!non_negative_finite(curvature_noise_rad2pm3)) return "curvature_noise_rad2pm3";
  if (!positive_finite(initial_curvature_std_radpm)) return "initial_curvature_std_radpm";
  if (!positive_finite(curvature_max_radpm)) return "curvature_max_radpm";
  if (!positive_finite(torque_noise_nm2)) return "torque_noise_nm2";
  if (!positive_finite(momentum_noise_kg2m4ps2)) return "momentum_noise_kg2m4ps2";
  if (!non_negative_finite(torque_process_nm2s)) return "torque_process_nm2s";
  if (!positive_finite(initial_std_rad)) return "initial_std_rad";
  if (!positive_finite(alpha_max_rad) || alpha_max_rad > 1.5f) return "alpha_max_rad";
  if (!positive_finite(gate_nis)) return "gate_nis";
  if (reacquire_windows == 0) return "reacquire_windows";
  if (!positive_finite(p_min_rad2)) return "p_min_rad2";
  if (!positive_finite(p_max_rad2) || p_max_rad2 < p_min_rad2 ||
      p_max_rad2 < initial_std_rad * initial_std_rad)
    return "p_max_rad2";
  return nullptr;
}

SlopeEkf::SlopeEkf(const RobotParams& robot, const Params& params)
    : params_(params),
      r_m_(robot.r),
      c_w_(robot.c_w),
      terms_(InertiaTerms::from(robot)),
      window_ticks_(ticks_of(params.window_s, params.dt_s)) {
  reset();
}

void SlopeEkf::reset() {
  open_ = false;
  ticks_ = 0;
  est_ = SlopeEstimate{};
  reset_covariance();
  rejected_run_ = 0;
  rejected_total_ = 0;
}

void SlopeEkf::reset_covariance() {
  const float sa = params_.initial_std_rad;
  const float sk = params_.initial_curvature_std_radpm;
  p_.setZero();
  p_(0, 0) = sa * sa;
  p_(1, 1) = sk * sk;
  p_(2, 2) = params_.momentum_noise_kg2m4ps2;
  est_.variance_rad2 = p_(0, 0);
}

void SlopeEkf::anchor_momentum(float theta_b, float dtheta_b, float dtheta_w) {
  momentum_ = momentum(params_.model, terms_, theta_b, dtheta_b, dtheta_w, est_.alpha_rad).m;
  p_.row(2).setZero();
  p_.col(2).setZero();
  p_(2, 2) = params_.momentum_noise_kg2m4ps2;
}

SlopeEkf::Integrands SlopeEkf::integrands(const Input& in) {
  const float rates = in.dtheta_b_radps * in.dtheta_w_radps;
  const float s = std::sin(in.theta_b_rad);
  return {in.dtheta_w_radps - in.dtheta_b_radps, s, s * rates, std::cos(in.theta_b_rad) * rates};
}

void SlopeEkf::start_window(const Input& in, const Integrands& at_start) {
  window_ = SlopeWindowT<float>{};
  window_.theta_b0 = window_.theta_b1 = in.theta_b_rad;
  window_.dtheta_b0 = window_.dtheta_b1 = in.dtheta_b_radps;
  window_.dtheta_w0 = window_.dtheta_w1 = in.dtheta_w_radps;
  last_ = at_start;
  sum_tau_ = 0.0f;
  distance_m_ = 0.0f;
  ticks_ = 0;
  open_ = true;
}

SlopeEstimate SlopeEkf::update(const Input& in) {
  est_.status = SlopeUpdateStatus::kPending;
  const bool finite = std::isfinite(in.theta_b_rad) && std::isfinite(in.dtheta_b_radps) &&
                      std::isfinite(in.dtheta_w_radps) && std::isfinite(in.tau_applied_nm);
  if (!finite || !in.balancing || in.saturated) {
    // Frozen: alpha and kappa hold (the wheels may spin in the air, so no travel is trusted);
    // the slope's variance still grows with time and speed up to p_max, as the ground under
    // the robot may change meanwhile.
    const float speed = finite ? std::fabs(r_m_ * in.dtheta_w_radps) : 0.0f;
    p_(0, 0) = std::min(
        p_(0, 0) +
            (params_.process_noise_rad2ps + params_.process_noise_rad2pm * speed) * params_.dt_s,
        params_.p_max_rad2);
    est_.variance_rad2 = p_(0, 0);
    open_ = false;
    est_.status = finite ? SlopeUpdateStatus::kFrozen : SlopeUpdateStatus::kBadInput;
    return est_;
  }
  if (!open_) {
    start_window(in, integrands(in));
    anchor_momentum(in.theta_b_rad, in.dtheta_b_radps, in.dtheta_w_radps);
    return est_;
  }

  // Trapezoidal sums of the window means; the torque is the one held over the tick just ended.
  const Integrands& before = last_;
  const Integrands now = integrands(in);
  window_.mean_dphi += 0.5f * (before.dphi + now.dphi);
  window_.mean_sin_theta_b += 0.5f * (before.sin_b + now.sin_b);
  window_.mean_sin_rates += 0.5f * (before.sin_rates + now.sin_rates);
  window_.mean_cos_rates += 0.5f * (before.cos_rates + now.cos_rates);
  distance_m_ += 0.5f * r_m_ * (window_.dtheta_w1 + in.dtheta_w_radps) * params_.dt_s;
  window_.theta_b1 = in.theta_b_rad;
  window_.dtheta_b1 = in.dtheta_b_radps;
  window_.dtheta_w1 = in.dtheta_w_radps;
  sum_tau_ += in.tau_applied_nm;
  last_ = now;
  if (++ticks_ < window_ticks_) return est_;

  close_window();
  start_window(in, now);  // windows share their end sample
  return est_;
}

void SlopeEkf::close_window() {
  const float n = static_cast<float>(ticks_);
  SlopeWindowT<float> w = window_;
  w.duration_s = n * params_.dt_s;
  w.mean_dphi /= n;
  w.mean_sin_theta_b /= n;
  w.mean_sin_rates /= n;
  w.mean_cos_rates /= n;
  const float t = w.duration_s;
  const float ds = distance_m_;
  const float meas = slope_measurement(params_.model, sum_tau_ / n);

  // The window's torque balance at the slope of its middle, alpha + kappa ds / 2, split into
  // the momentum change and the rest: h = (M_end - M_start) / T + g (slope_observation.hpp).
  const float alpha_mid = est_.alpha_rad + 0.5f * ds * est_.curvature_radpm;
  const SlopeEndAnglesT<float> e = end_angles(w, alpha_mid);
  const SlopeObservationT<float> o = observe(params_.model, terms_, c_w_, w, alpha_mid, e);
  const SlopeMomentumT<float> m0 = momentum_at(params_.model, terms_, e.c0, e.s0, w.dtheta_b0, w.dtheta_w0);
  const SlopeMomentumT<float> m1m = momentum_at(params_.model, terms_, e.c1, e.s1, w.dtheta_b1, w.dtheta_w1);
  const float g = o.h - (m1m.m - m0.m) / t;
  const float dg = o.dh_dalpha - (m1m.dm_dalpha - m0.dm_dalpha) / t;
  const float y_window = meas - o.h;  // the window's own residual (used to re-acquire)

  // Predict to the window's end (eq 22, f = the slope carried along the travelled path and
  // the momentum integrated, eq 2: dM/dt = tau - g): alpha += kappa ds, kappa holds,
  // M += T (tau - g). Q = diag(q_t T + q_s |ds|, q_k |ds|, q_M T).
  Eigen::Matrix3f f = Eigen::Matrix3f::Identity();
  f(0, 1) = ds;
  f(2, 0) = -t * dg;
  f(2, 1) = -0.5f * t * ds * dg;
  Eigen::Matrix3f q = Eigen::Matrix3f::Zero();
  q(0, 0) = params_.process_noise_rad2ps * t + params_.process_noise_rad2pm * std::fabs(ds);
  q(1, 1) = params_.curvature_noise_rad2pm3 * std::fabs(ds);
  q(2, 2) = params_.torque_process_nm2s * t;
  const Eigen::Vector3f x_prior(est_.alpha_rad + est_.curvature_radpm * ds, est_.curvature_radpm,
                                momentum_ + t * (meas - g));
  const Eigen::Matrix3f p_prior = f * p_ * f.transpose() + q;

  // Measure the momentum at the window's end sample (eq 25): z = M(sample, alpha), H = [dM/da, 0, -1]
  // on the residual z - M_state.
  const SlopeMomentumT<float> m1 =
      momentum(params_.model, terms_, w.theta_b1, w.dtheta_b1, w.dtheta_w1, x_prior(0));
  const float nu = m1.m - x_prior(2);
  const Eigen::RowVector3f h(-m1.dm_dalpha, 0.0f, 1.0f);
  const float s = (h * p_prior * h.transpose())(0, 0) + params_.momentum_noise_kg2m4ps2;
  est_.innovation_nm = nu / t;
  est_.nis = nu * nu / s;

  if (est_.nis > params_.gate_nis) {
    ++rejected_total_;
    if (++rejected_run_ < params_.reacquire_windows) {
      // Gated out (an impact, a glitch): the slope holds, its covariance is the prior's, and
      // the momentum is taken afresh from this window's end sample.
      p_ = p_prior;
      store(Eigen::Vector3f(est_.alpha_rad, est_.curvature_radpm, 0.0f), SlopeUpdateStatus::kRejected);
      anchor_momentum(w.theta_b1, w.dtheta_b1, w.dtheta_w1);
      return;
    }
    // Rejections in a row: the slope has really changed (a corner). The prior is wrong, not
    // this window: restart from the initial covariance with no curvature and solve this
    // window's own torque balance for alpha (one Gauss-Newton step from the prior).
    reset_covariance();
    const float ha = o.dh_dalpha;
    const float pa = p_(0, 0);
    const float sa = ha * ha * pa + params_.torque_noise_nm2;
    const float k = pa * ha / sa;
    p_(0, 0) = (1.0f - k * ha) * (1.0f - k * ha) * pa + k * k * params_.torque_noise_nm2;
    est_.innovation_nm = y_window;
    rejected_run_ = 0;
    store(Eigen::Vector3f(alpha_mid + k * y_window, 0.0f, 0.0f), SlopeUpdateStatus::kReacquired);
    anchor_momentum(w.theta_b1, w.dtheta_b1, w.dtheta_w1);
    return;
  }
  rejected_run_ = 0;
  Eigen::Vector3f x = x_prior;
  joseph_update(x, p_prior, h, nu, s);
  store(x, SlopeUpdateStatus::kUpdated);
}

void SlopeEkf::joseph_update(Eigen::Vector3f& x, const Eigen::Matrix3f& p,
                             const Eigen::RowVector3f& h, float y, float s) {
  // Update (eq 26), Joseph form: (I - K H) P (I - K H)^T + K R K^T stays positive in float.
  const Eigen::Vector3f k = p * h.transpose() / s;
  const Eigen::Matrix3f a = Eigen::Matrix3f::Identity() - k * h;
  p_ = a * p * a.transpose() + k * params_.momentum_noise_kg2m4ps2 * k.transpose();
  x += k * y;
}

void SlopeEkf::store(const Eigen::Vector3f& x, SlopeUpdateStatus status) {
  p_(0, 0) = std::clamp(p_(0, 0), params_.p_min_rad2, params_.p_max_rad2);
  const float kmax2 = params_.curvature_max_radpm * params_.curvature_max_radpm;
  p_(1, 1) = std::clamp(p_(1, 1), params_.p_min_rad2, kmax2);
  // Keep P a covariance after the clamps: |P01| <= sqrt(P00 P11).
  const float c = std::sqrt(p_(0, 0) * p_(1, 1));
  p_(0, 1) = p_(1, 0) = std::clamp(0.5f * (p_(0, 1) + p_(1, 0)), -c, c);
  est_.alpha_rad = std::clamp(x(0), -params_.alpha_max_rad, params_.alpha_max_rad);
  est_.curvature_radpm =
      std::clamp(x(1), -params_.curvature_max_radpm, params_.curvature_max_radpm);
  momentum_ = x(2);
  est_.variance_rad2 = p_(0, 0);
  est_.status = status;
}

}  // namespace twip
