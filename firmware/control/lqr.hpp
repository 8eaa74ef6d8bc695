#pragma once
// Linear-quadratic balancing controller, the paper's baseline (eq 28-29).
//
// Usage:
//   twip::Lqr lqr{robot, twip::Lqr::Params{}};  // gains from lqr_gains.hpp (paper Q, R)
//   twip::ControllerOutput out = lqr.update(input);  // out.tau_nm: planar torque
//
// tau = +K (x - x_ref) with x_ref = [0, 0, pos_ref / r, vel_ref / r]: with DESIGN.md's sign
// convention the paper's u = -K x_err is u = -tau. The pitch reference is 0 (the baseline
// knows no slope); the gains come from the host CARE tool, see lqr_gains.hpp, and validate()
// checks that they stabilise the robot the controller is built for (its r turns the path
// into theta_w).

#include <array>

#include "firmware/control/controller_io.hpp"
#include "firmware/control/lqr_gains.hpp"
#include "firmware/model/robot_params.hpp"

namespace twip {

class Lqr {
 public:
  struct Params {
    // N m/rad, N m s/rad, N m/rad, N m s/rad: gains on [theta_b, dtheta_b, theta_w, dtheta_w]
    // (the compiled-in set is for lqr_gains::kRobot; a host runner designs one for its robot)
    std::array<float, 4> gain = lqr_gains::kGain;

    // nullptr, or the robot's bad field, "gain" (not finite, or the closed loop on `robot`
    // is unstable: state_feedback_check.hpp).
    const char* validate(const RobotParams& robot) const;
  };

  Lqr(const RobotParams& robot, const Params& params) : p_(params), r_m_(robot.r) {}
  void reset() {}  // stateless
  ControllerOutput update(const ControllerInput& in) const;

 private:
  Params p_;
  float r_m_;  // m, wheel radius
};

}  // namespace twip
