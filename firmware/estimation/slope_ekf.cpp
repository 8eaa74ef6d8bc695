#include "firmware/estimation/slope_ekf.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace twip {

namespace {

bool positive_finite(float v) { return v > 0.0f && std::isfinite(v); }
bool non_negative_finite(float v) { return v >= 0.0f && std::isfinite(v); }

// The integrands of the window means at one sample: dphi, sin th_b, sin/cos th_b dth_b dth_w.
struct Integrands {
  float dphi, sin_b, sin_rates, cos_rates;
};

Integrands integrands(float theta_b, float dtheta_b, float dtheta_w) {
  const float rates = dtheta_b * dtheta_w;
  const float s = std::sin(theta_b);
  return {dtheta_w - dtheta_b, s, s * rates, std::cos(theta_b) * rates};
}

}  // namespace

const char* SlopeEkf::Params::validate() const {
  if (robot.validate() != nullptr) return "robot";
  if (model != SlopeObservationModel::kWheelTorque && model != SlopeObservationModel::kPaperBody &&
      model != SlopeObservationModel::kTorqueFree)
    return "model";
  if (!positive_finite(dt_s)) return "dt_s";
  if (window_ticks == 0 || window_ticks > 10000) return "window_ticks";
  if (!non_negative_finite(process_noise_rad2ps)) return "process_noise_rad2ps";
  if (!non_negative_finite(process_noise_rad2pm)) return "process_noise_rad2pm";
  if (!non_negative_finite(curvature_noise_rad2pm3)) return "curvature_noise_rad2pm3";
  if (!positive_finite(initial_curvature_std_radpm)) return "initial_curvature_std_radpm";
  if (!positive_finite(curvature_max_radpm)) return "curvature_max_radpm";
  if (!positive_finite(torque_noise_nm2)) return "torque_noise_nm2";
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

SlopeEkf::SlopeEkf(const Params& params)
    : params_(params), terms_(InertiaTerms::from(params.robot)) {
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
  p_ << sa * sa, 0.0f, 0.0f, sk * sk;
  est_.variance_rad2 = p_(0, 0);
}

void SlopeEkf::start_window(const Input& in) {
  window_ = SlopeWindowT<float>{};
  window_.theta_b0 = window_.theta_b1 = in.theta_b_rad;
  window_.dtheta_b0 = window_.dtheta_b1 = in.dtheta_b_radps;
  window_.dtheta_w0 = window_.dtheta_w1 = in.dtheta_w_radps;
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
    const float speed = finite ? std::fabs(params_.robot.r * in.dtheta_w_radps) : 0.0f;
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
    start_window(in);
    return est_;
  }

  // Trapezoidal sums of the window means; the torque is the one held over the tick just ended.
  const Integrands before = integrands(window_.theta_b1, window_.dtheta_b1, window_.dtheta_w1);
  const Integrands now = integrands(in.theta_b_rad, in.dtheta_b_radps, in.dtheta_w_radps);
  window_.mean_dphi += 0.5f * (before.dphi + now.dphi);
  window_.mean_sin_theta_b += 0.5f * (before.sin_b + now.sin_b);
  window_.mean_sin_rates += 0.5f * (before.sin_rates + now.sin_rates);
  window_.mean_cos_rates += 0.5f * (before.cos_rates + now.cos_rates);
  distance_m_ += 0.5f * params_.robot.r * (window_.dtheta_w1 + in.dtheta_w_radps) * params_.dt_s;
  window_.theta_b1 = in.theta_b_rad;
  window_.dtheta_b1 = in.dtheta_b_radps;
  window_.dtheta_w1 = in.dtheta_w_radps;
  sum_tau_ += in.tau_applied_nm;
  if (++ticks_ < params_.window_ticks) return est_;

  close_window();
  start_window(in);  // windows share their end sample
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

  // Predict to the window's end (eq 22 with f = the slope carried along the travelled path):
  // alpha += kappa ds, kappa holds; Q = diag(q_t T + q_s |ds|, q_k |ds|).
  const float ds = distance_m_;
  Eigen::Matrix2f f;
  f << 1.0f, ds, 0.0f, 1.0f;
  Eigen::Matrix2f q = Eigen::Matrix2f::Zero();
  q(0, 0) = params_.process_noise_rad2ps * w.duration_s + params_.process_noise_rad2pm * std::fabs(ds);
  q(1, 1) = params_.curvature_noise_rad2pm3 * std::fabs(ds);
  const Eigen::Vector2f x_prior(est_.alpha_rad + est_.curvature_radpm * ds, est_.curvature_radpm);
  const Eigen::Matrix2f p_prior = f * p_ * f.transpose() + q;

  // The window's mean torque sees the slope along the window, alpha at its middle:
  // alpha_end - kappa ds / 2 (eq 25 with H = dh/dalpha [1, -ds/2]).
  const float alpha_mid = x_prior(0) - 0.5f * ds * x_prior(1);
  const SlopeObservationT<float> o = observe(params_.model, terms_, params_.robot.c_w, w, alpha_mid);
  const float y = slope_measurement(params_.model, sum_tau_ / n) - o.h;
  const Eigen::RowVector2f h(o.dh_dalpha, -0.5f * ds * o.dh_dalpha);
  float s = (h * p_prior * h.transpose())(0, 0) + params_.torque_noise_nm2;
  est_.innovation_nm = y;
  est_.nis = y * y / s;

  Eigen::Matrix2f p_use = p_prior;
  Eigen::Vector2f x_use = x_prior;
  if (est_.nis > params_.gate_nis) {
    ++rejected_total_;
    if (++rejected_run_ < params_.reacquire_windows) {
      // Gated out: the estimate holds (no measurement moves it), its covariance is the prior's.
      p_ = p_prior;
      store(Eigen::Vector2f(est_.alpha_rad, est_.curvature_radpm), SlopeUpdateStatus::kRejected);
      return;
    }
    // Rejections in a row: the slope has really changed (a corner). The prior is wrong, not
    // this window: restart from the initial covariance with no curvature and take this window.
    reset_covariance();
    p_use = p_;
    x_use(1) = 0.0f;
    const float mid = x_use(0);
    const SlopeObservationT<float> o2 = observe(params_.model, terms_, params_.robot.c_w, w, mid);
    const Eigen::RowVector2f h2(o2.dh_dalpha, 0.0f);
    est_.innovation_nm = slope_measurement(params_.model, sum_tau_ / n) - o2.h;
    s = o2.dh_dalpha * o2.dh_dalpha * p_use(0, 0) + params_.torque_noise_nm2;
    joseph_update(x_use, p_use, h2, est_.innovation_nm, s);
    rejected_run_ = 0;
    store(x_use, SlopeUpdateStatus::kReacquired);
    return;
  }
  rejected_run_ = 0;
  joseph_update(x_use, p_use, h, y, s);
  store(x_use, SlopeUpdateStatus::kUpdated);
}

void SlopeEkf::joseph_update(Eigen::Vector2f& x, const Eigen::Matrix2f& p,
                             const Eigen::RowVector2f& h, float y, float s) {
  // Update (eq 26), Joseph form: (I - K H) P (I - K H)^T + K R K^T stays positive in float.
  const Eigen::Vector2f k = p * h.transpose() / s;
  const Eigen::Matrix2f a = Eigen::Matrix2f::Identity() - k * h;
  p_ = a * p * a.transpose() + k * params_.torque_noise_nm2 * k.transpose();
  x += k * y;
}

void SlopeEkf::store(const Eigen::Vector2f& x, SlopeUpdateStatus status) {
  p_(0, 0) = std::clamp(p_(0, 0), params_.p_min_rad2, params_.p_max_rad2);
  const float kmax2 = params_.curvature_max_radpm * params_.curvature_max_radpm;
  p_(1, 1) = std::clamp(p_(1, 1), params_.p_min_rad2, kmax2);
  // Keep P a covariance after the clamps: |P01| <= sqrt(P00 P11).
  const float c = std::sqrt(p_(0, 0) * p_(1, 1));
  p_(0, 1) = p_(1, 0) = std::clamp(0.5f * (p_(0, 1) + p_(1, 0)), -c, c);
  est_.alpha_rad = std::clamp(x(0), -params_.alpha_max_rad, params_.alpha_max_rad);
  est_.curvature_radpm =
      std::clamp(x(1), -params_.curvature_max_radpm, params_.curvature_max_radpm);
  est_.variance_rad2 = p_(0, 0);
  est_.status = status;
}

}  // namespace twip
