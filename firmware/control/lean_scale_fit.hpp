#pragma once
// LeanScaleFit: how far the body's lean departs from the model's equilibrium lean, fitted as
//
//   theta_b - theta_eq = offset + scale theta_eq        (theta_eq = asin(d / n12), eq 10)
//
// by a two-state Kalman filter on [offset, scale] with random-walk states. A body whose
// n12 = m_b g l_c is not the model's needs asin(d / n12_true): a lean error proportional to the
// lean (scale = n12 / n12_true - 1, small leans); the offset is the pitch estimate's (an
// accelerometer x offset) or a centre of mass off the body axis. The equation holds only where
// the robot is near static (it says nothing while the body swings or the speed is being
// corrected), so each tick's measurement variance is inflated by
//
//   w = 1 + (dtheta_b / static_pitch_rate_radps)^2 + (speed_error / static_speed_error_mps)^2
//
// and the scale's row is frozen while `learn_scale` is false (lqr-epe's start hold). Between
// slopes of one sign a single offset and a scale cannot be told apart; the priors (offset_sd_rad,
// scale_sd) decide there, and the fit keeps every tick since the release (memories of
// memory_s), so it separates them as soon as the lean changes. Before it lqr-epe learnt the scale
// by a normalised LMS on what a 1 s offset low pass left, which took the offset's share of each
// slope change and settled short of the body's scale (lean_trim.hpp has the figures).
//
//   LeanScaleFit fit(LeanScaleFit::Params{});    // params.validate() == nullptr
//   fit.update(theta_b, theta_eq, dtheta_b, speed_error, learn_scale);
//   const float scale = fit.scale();             // clamped to [min_scale, max_scale]

#include <Eigen/Core>

namespace twip {

class LeanScaleFit {
 public:
  struct Params {
    float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, update period
    float noise_rad2s = 1e-3f;        // rad^2 s, lean residual's variance x correlation time (a static tick)
    float memory_s = 20.0f;           // s, time over which each state may drift by one residual's sd
    float offset_sd_rad = 0.05f;      // rad, prior sd of the offset at reset
    float scale_sd = 0.25f;           // -, prior sd of the scale at reset
    float static_pitch_rate_radps = 0.3f;  // rad/s, pitch rate that halves a tick's weight
    float static_speed_error_mps = 0.2f;   // m/s, speed error that halves a tick's weight
    float min_scale = -0.5f;          // -, the body's n12 up to 2x the model's
    float max_scale = 0.5f;           // -, down to 1 / 1.5 of it
    const char* validate() const;
  };

  explicit LeanScaleFit(const Params& params);
  void reset();
  // One tick: the measured pitch, the model's equilibrium lean, the pitch rate and the speed
  // error (m/s, measured - reference). A non-finite input leaves the fit unchanged.
  void update(float theta_b_rad, float theta_eq_rad, float dtheta_b_radps, float speed_error_mps, bool learn_scale);
  float scale() const;
  float offset_rad() const { return x_(0); }

 private:
  Params p_;
  Eigen::Vector2f x_ = Eigen::Vector2f::Zero();  // [offset rad, scale -]
  Eigen::Matrix2f cov_ = Eigen::Matrix2f::Zero();
};

}  // namespace twip
