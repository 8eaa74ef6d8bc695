#pragma once
// SMC with equilibrium-point estimation, the paper's proposed controller (Sec III-B, C).
//
// Usage:
//   twip::SmcEpe smc_epe{robot, twip::SmcEpe::Params{}};  // paper: rho = 5
//   twip::ControllerOutput out = smc_epe.update(input);
//
// The Smc law of eq (17)-(18) with theta_b_ref = the EPE estimate input.theta_b_eq_rad
// (eq 27) and f-hat, g-hat evaluated at input.alpha_hat_rad, so the slope torque
// n22 sin(alpha) of eq (2) is fed forward; the smaller model error lets rho drop to 5.

#include "firmware/control/controller_io.hpp"
#include "firmware/control/smc.hpp"

namespace twip {

class SmcEpe {
 public:
  static constexpr float kRho = 5.0f;  // rad/s^2, switching gain (paper Sec IV)
  struct Params {
    Smc::Params smc{.rho = kRho};  // same surface and boundary layer; rho = 5 (paper Sec IV)

    // The surface for `robot` (Smc::Params::for_robot) with this mode's rho.
    static Params for_robot(const RobotParams& robot) {
      Params p;
      p.smc = Smc::Params::for_robot(robot);
      p.smc.rho = kRho;
      return p;
    }
    const char* validate(const RobotParams& robot) const { return smc.validate(robot); }
  };

  SmcEpe(const RobotParams& robot, const Params& params) : smc_(robot, params.smc) {}
  void reset() { smc_.reset(); }
  ControllerOutput update(const ControllerInput& in) const {
    return smc_.law(in, in.theta_b_eq_rad, in.theta_b_eq_rate_radps, in.alpha_hat_rad);
  }

 private:
  Smc smc_;
};

}  // namespace twip
