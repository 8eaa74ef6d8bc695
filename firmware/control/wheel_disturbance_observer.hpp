#pragma once
// WheelDisturbanceObserver: the torque the ground takes out of the wheel equation, estimated
// from the motion and the applied torque (a generalised-momentum observer, no acceleration
// is differentiated). lqr-epe feeds it forward and leans for it.
//
//   WheelDisturbanceObserver dob(robot, WheelDisturbanceObserver::Params{});  // robot: m12, m22, n22, c_w
//   dob.reset(in);                              // when balancing starts
//   const WheelDisturbance d = dob.update(in);  // every tick while balancing
//
// Wheel equation (2) written for the wheel's generalised momentum
//   p_w = m22 dth_w + m12 cos(th_b + a) dth_b:
//   dp_w/dt = tau - c_w phi_dot - d,  d = n22 sin(a) + m12 sin(th_b + a) da/dt dth_b
// (the dth_b^2 terms cancel exactly). d is the slope torque plus a small terrain-rate term
// and whatever else pushes on the wheel (an impact's impulse, a model error). The observer
//   p_hat += dt (tau - c_w phi_dot - d_hat),  d_hat = K (p_hat - p_w)
// makes d_hat a first-order lag of d with time constant 1/K (55 ms at K = 18 1/s): several
// times faster than the SlopeEkf's re-acquisition after a corner of the ground (five gated
// 20 ms windows, then convergence), at the price of rate noise times K in d_hat.
//
// The wheel equation is the loaded wheels' (the whole robot's mass on them): a wheel that
// lifts off or slips spins at its motor torque over its own inertia, and d_hat would read
// that as a ground torque (K m22 = 7 N m per rad/s of the wheels' mean rate). lqr-epe leans
// for d with d - k1 asin(d / n12), about -1.05 d: more braking, a faster spin-down of the
// light wheel, a larger d; on a 3 cm bump that loop ran to the motors' limit within 30 ms.
// While Input::wheels_slipping (WheelSlipDetector) d_hat is held and the momentum
// prediction realigned to it (p_hat = p + d_hat / K), so it resumes from the held value.

#include "firmware/model/robot_params.hpp"

namespace twip {

struct WheelDisturbance {
  float torque_nm = 0.0f;  // d_hat: n22 sin(alpha) on steady ground
  float alpha_rad = 0.0f;  // the slope that torque means: asin(d_hat / n22), clamped
};

class WheelDisturbanceObserver {
 public:
  struct Params {
    float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, update period
    float gain_per_s = 18.0f;       // 1/s, K: bandwidth of d_hat (tuned in the issue 4 study)
    float alpha_max_rad = 0.610865f;  // rad, 35 deg: clamp of alpha_rad (terrain bound, eq 12)

    const char* validate(const RobotParams& robot) const;  // nullptr, "robot" or the bad field
  };

  struct Input {
    float theta_b_rad = 0.0f;
    float dtheta_b_radps = 0.0f;
    float dtheta_w_radps = 0.0f;
    float tau_applied_nm = 0.0f;  // planar torque applied over the tick just ended
    bool wheels_slipping = false;  // the wheels do not roll with the body: d_hat is held
  };

  // `robot`: the wheel equation's m12, m22, n22 and c_w.
  WheelDisturbanceObserver(const RobotParams& robot, const Params& params);
  // Starts from zero disturbance at the momentum `in` describes.
  void reset(const Input& in);
  // A non-finite input leaves the estimate as it was; so does Input::wheels_slipping.
  WheelDisturbance update(const Input& in);

 private:
  float momentum(const Input& in) const;

  Params p_;
  float c_w_;  // N m s/rad, wheel damping
  InertiaTerms m_;
  float s_max_;  // sin(alpha_max_rad)
  float p_hat_ = 0.0f;  // kg m^2/s, predicted wheel momentum
  WheelDisturbance est_{};
};

}  // namespace twip
