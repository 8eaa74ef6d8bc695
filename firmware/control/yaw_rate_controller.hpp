#pragma once
// YawRateController: the wheels' torque difference tau_R - tau_L that makes the yaw rate
// follow its reference.
//
//   YawRateController yaw(robot, YawRateController::Params{});  // params.validate(robot) == nullptr
//   const YawCommand c = yaw.update({ref.yaw_rate_radps, ref.yaw_accel_radps2,
//                                    head.yaw_rate_radps, att.theta_b_rad, yaw_clipped});
//   alloc.update(tau_nm, c.diff_torque_nm);
//
// The yaw row of the plant (sim_host/plant/README.md, "Yaw"), k = track / (2 r):
//   J(th_b) ddpsi = k (tau_R - tau_L) - c_w k^2 dpsi,   J = j0 + j_pitch sin^2 th_b
// (the pitch-yaw term 2 j_pitch sin cos dth_b dpsi is left to the feedback: it is below
// 0.1 Nm at 0.5 rad/s and 0.5 rad/s of pitch rate). Inverting it with the reference's own
// acceleration as feed-forward and a PI on the rate error e = ref - dpsi,
//   tau_R - tau_L = (J / k) (dpsi_ref' + kp e + ki int e) + c_w k dpsi_ref,
// leaves the error dynamics e'' + kp e' + ki e = 0: kp = 20 1/s, ki = 100 1/s^2 put a double
// pole at 10 rad/s (no overshoot), and the feed-forward makes a reference ramp tracked with
// no lag at all when the model holds. The integral absorbs a model error (inertia, friction,
// ground). It stops while the allocator has clipped the difference (no wind-up when balance
// takes the whole torque budget) and is bounded to max_integral_rad.

#include "firmware/model/robot_params.hpp"

namespace twip {

struct YawCommand {
  float diff_torque_nm = 0.0f;  // tau_R - tau_L asked of the allocator
  float rate_error_radps = 0.0f;
};

class YawRateController {
 public:
  struct Params {
    float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, update period
    bool enabled = true;          // false: no torque difference at all (the planar robot)
    float kp_per_s = 20.0f;       // 1/s, proportional gain on the yaw-rate error
    float ki_per_s2 = 100.0f;     // 1/s^2, integral gain (double pole at sqrt(ki) = 10 rad/s)
    float max_integral_rad = 0.05f;  // rad, |int e dt| bound: ki x 0.05 = 5 rad/s^2 of correction

    const char* validate(const RobotParams& robot) const;  // nullptr, "robot" or the bad field
  };

  struct Input {
    float yaw_rate_ref_radps = 0.0f;
    float yaw_accel_ref_radps2 = 0.0f;  // d(ref)/dt, the feed-forward
    float yaw_rate_radps = 0.0f;        // estimate
    float theta_b_rad = 0.0f;           // estimated pitch, for J(th_b)
    bool clipped = false;               // the allocator clipped the previous difference
  };

  // `robot`: the yaw model (r, track_m, I_bz, m_w, I_w, m_b, l_c, I_b, c_w).
  YawRateController(const RobotParams& robot, const Params& params);
  void reset() { integral_rad_ = 0.0f; }
  YawCommand update(const Input& in);

 private:
  Params p_;
  float c_w_;  // N m s/rad, wheel damping
  YawTermsT<float> yaw_;
  float integral_rad_ = 0.0f;  // int e dt
};

}  // namespace twip
