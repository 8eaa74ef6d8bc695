#pragma once
// SlopeEkf: the paper's extended Kalman filter for the ground slope alpha (eq 22-26), with the
// state [alpha, kappa, M]: kappa = d alpha / ds, the path's curvature, and M the model's
// generalised momentum (eq 2's wheel momentum by default) at the open window's start.
//
//   SlopeEkf ekf(robot, SlopeEkf::Params{});                // params.validate(robot) == nullptr
//   SlopeEkf::Input in{att.theta_b_rad, att.dtheta_b_radps, odo.dtheta_w_radps,
//                      last_applied_tau_nm, mode == Mode::kBalance, last_tick_saturated};
//   const SlopeEstimate s = ekf.update(in);                 // s.alpha_rad (call every tick)
//
// Observation model: eq (2), the wheel equation, by default; the paper's eq (24) stays
// selectable through Params::model (slope_observation.hpp derives both and gives the numbers:
// dh/dalpha = 34 N m/rad for eq (2) against 0..0.4 N m/rad for eq (24)). Both are used in
// impulse form over a window of window_s (20 ms, in whole ticks of dt_s): tau = dM/dt + g
// (g: gravity, damping, Coriolis), so over a window M_end = M_start + T (mean tau - mean g), no
// acceleration has to be differentiated. The filter integrates M with the applied torque and
// measures it at each window's end sample (z = M(sample, alpha), R = momentum_noise): a
// sample's rate noise enters once, where a per-window innovation (M_end - M_start)/T would
// see it twice, in the two windows sharing the sample, with opposite signs (on a fixed slope
// with the unit test's noise: 0.17 deg RMS this way, 0.40 with per-window innovations and
// the same curvature state). The slope is updated once per window and refers to its end;
// g is evaluated at the slope of the window's middle, alpha + kappa ds / 2 (ds = r * the
// wheel angle travelled in the window).
//
// Process model (eq 22), per window, in distance not time (on terrain the slope changes with
// distance travelled): alpha += kappa ds, kappa holds, M += T (tau - g);
// Q = diag(q_t T + q_s |ds|, q_k |ds|, q_M T). Without kappa the random walk lags a curved
// ground (0.18 s on paper-sine at 0.3 m/s, 2.7 deg RMS; README "Slope-estimate health").
// The paper's eq (23) (eq 2 solved for alpha through
// arcsin, where its "ddth_b^2" means dth_b^2) is not dynamics but the same torque balance the
// update uses, inverted: as f_k it would use each torque sample twice (prediction and update,
// correlated errors), it is undefined when the arcsin argument leaves [-1, 1] (any torque
// transient beyond n22 = 34.5 N m), and its Phi = df/dalpha is near 0, so P would collapse to
// the process noise and the filter would follow every torque sample.
//
// Robustness: a window whose normalised innovation squared exceeds gate_nis is rejected (an
// impact, a rate glitch at a window end): the slope holds and M is taken afresh from the
// window's end sample. After reacquire_windows rejections in a row the slope is taken to
// have really changed (a corner of the terrain): P is reset to its initial value, kappa to 0,
// and alpha is solved from that window's own torque balance (status kReacquired), so no
// estimate is held longer than reacquire_windows windows. alpha is clamped to
// +-alpha_max_rad, P_alpha to [p_min, p_max], kappa to +-curvature_max (Joseph-form update,
// so P stays positive in float). A window in which the motors saturated or
// the robot was not balancing is discarded (the estimate is frozen): the torque then no longer
// follows eq (2) closely (current limit, wheels lifted, robot held by hand). P still grows with
// the process noise up to p_max, since the slope under the robot may change meanwhile.

#include <cstdint>

#include <Eigen/Core>

#include "firmware/estimation/slope_observation.hpp"
#include "firmware/model/robot_params.hpp"

namespace twip {

enum class SlopeUpdateStatus : uint8_t {
  kPending = 0,   // window in progress, no update this tick
  kUpdated = 1,   // window closed, measurement accepted
  kRejected = 2,  // window closed, measurement failed the innovation gate
  kFrozen = 3,    // not balancing or saturated: window discarded, no update
  kBadInput = 4,  // a non-finite input: window discarded, no update
  kReacquired = 5,  // window closed after reacquire_windows rejections: P reset, window taken
};

struct SlopeEstimate {
  float alpha_rad = 0.0f;      // estimated slope, uphill in +x positive
  float curvature_radpm = 0.0f;  // estimated d alpha / ds along the path, rad/m
  float variance_rad2 = 0.0f;    // P of alpha
  float innovation_nm = 0.0f;  // measurement - prediction of the last closed window
  float nis = 0.0f;            // innovation^2 / S of the last closed window
  SlopeUpdateStatus status = SlopeUpdateStatus::kFrozen;
};

class SlopeEkf {
 public:
  struct Params {
    SlopeObservationModel model =
        SlopeObservationModel::kWheelTorque;                       // eq (2); kPaperBody = eq (24)
    float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, update period
    float window_s = 0.02f;              // s, measurement window: a whole number of ticks of dt_s
    float process_noise_rad2ps = 1e-5f;  // rad^2/s, random walk in time q_t (0.18 deg/sqrt(s))
    float process_noise_rad2pm =
        5e-4f;  // rad^2/m, random walk per metre travelled q_s (1.3 deg/sqrt(m))
    float curvature_noise_rad2pm3 = 0.1f;  // rad^2/m^3, curvature random walk per metre q_k
    float initial_curvature_std_radpm = 1.0f;  // rad/m, sqrt(P0) of the curvature state
    float curvature_max_radpm = 10.0f;  // rad/m, curvature clamp (a convex corner's arc: 1/r = 9.3)
    // N m^2, R of a window's mean-torque residual, used when re-acquiring: 0.03 rad/s of
    // wheel-rate noise at both ends of a 20 ms window is 0.85 of it
    float torque_noise_nm2 = 1.0f;
    // (kg m^2/s)^2, R of one sample's momentum: m22 x 0.03 rad/s and m12 x 6 mrad/s of rate
    // noise give 1.7e-4
    float momentum_noise_kg2m4ps2 = 2e-4f;
    float torque_process_nm2s = 0.01f;  // N^2 m^2 s, unmodelled torque on the momentum (0.1 N m/sqrt(Hz))
    float initial_std_rad = 0.2f;     // rad, sqrt(P0) after reset and on re-acquisition
    float alpha_max_rad = 0.610865f;  // rad, 35 deg: estimate clamp (the terrain bound of eq 12)
    float gate_nis = 10.83f;          // innovation gate, chi-square 1 dof at 99.9 %
    uint32_t reacquire_windows = 3;   // rejections in a row that mean the slope changed
    float p_min_rad2 = 1e-8f;         // rad^2, covariance floor
    float p_max_rad2 = 0.3731f;       // rad^2, covariance ceiling: alpha_max^2
    // nullptr, "robot", or the first bad field ("window_s": not 1..10000 whole ticks of dt_s).
    const char* validate(const RobotParams& robot) const;
  };

  struct Input {
    float theta_b_rad = 0.0f;     // estimated pitch
    float dtheta_b_radps = 0.0f;  // estimated pitch rate
    float dtheta_w_radps = 0.0f;  // estimated absolute wheel rate
    float tau_applied_nm = 0.0f;  // planar torque (both motors) applied over the previous tick
    bool balancing = false;       // the robot is under closed-loop balance control
    bool saturated = false;       // a motor saturated in the previous tick
  };

  // `robot`: the model's masses, inertias, r and c_w.
  SlopeEkf(const RobotParams& robot, const Params& params);
  void reset();
  SlopeEstimate update(const Input& in);
  uint32_t rejected_count() const { return rejected_total_; }  // gated-out windows since reset
  uint32_t window_ticks() const { return window_ticks_; }       // window_s in ticks of dt_s

 private:
  // The integrands of the window means at one sample: dphi, sin th_b, sin/cos th_b dth_b dth_w.
  struct Integrands {
    float dphi, sin_b, sin_rates, cos_rates;
  };
  static Integrands integrands(const Input& in);
  // `at_start`: in's integrands (each sample's are computed once: a window's end sample
  // starts the next window).
  void start_window(const Input& in, const Integrands& at_start);
  void close_window();
  void reset_covariance();
  void anchor_momentum(float theta_b, float dtheta_b, float dtheta_w);
  void joseph_update(Eigen::Vector3f& x, const Eigen::Matrix3f& p, const Eigen::RowVector3f& h,
                     float y, float s);
  void store(const Eigen::Vector3f& x, SlopeUpdateStatus status);

  Params params_;
  float r_m_;    // m, wheel radius
  float c_w_;    // N m s/rad, wheel damping
  InertiaTerms terms_;
  uint32_t window_ticks_;  // window_s in ticks of dt_s, derived once
  SlopeWindowT<float> window_{};  // start sample and running sums of the open window
  Integrands last_{};             // the integrands of the window's latest sample
  float sum_tau_ = 0.0f;
  float distance_m_ = 0.0f;  // m, path travelled in the open window (r dth_w, trapezoidal)
  float momentum_ = 0.0f;  // kg m^2/s, the model's momentum at the open window's start
  Eigen::Matrix3f p_ = Eigen::Matrix3f::Zero();  // covariance of [alpha, kappa, momentum]
  uint32_t ticks_ = 0;  // ticks accumulated in the open window
  bool open_ = false;   // a start sample is held
  SlopeEstimate est_;
  uint32_t rejected_run_ = 0;
  uint32_t rejected_total_ = 0;
};

}  // namespace twip
