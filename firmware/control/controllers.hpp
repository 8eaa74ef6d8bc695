#pragma once
// The balancing controllers behind one run-time switch on ControllerKind (no virtual calls).
//
// Usage:
//   twip::Controllers ctl{robot, twip::Controllers::Params::for_robot(robot)};
//   twip::ControllerOutput out = ctl.update(command.controller, input);
//
// To add a kind: its row in controller_kinds.hpp, its class as a member with its Params
// here, and a case in update(). A number outside the table gives zero torque and
// ControllerStatus::kUnknownKind.

#include "firmware/control/controller_io.hpp"
#include "firmware/control/controller_kinds.hpp"
#include "firmware/control/lqr.hpp"
#include "firmware/control/smc.hpp"
#include "firmware/control/smc_epe.hpp"
#include "firmware/control/lqr_epe.hpp"
#include "firmware/model/robot_params.hpp"

namespace twip {

class Controllers {
 public:
  struct Params {
    Lqr::Params lqr{};
    Smc::Params smc{};
    SmcEpe::Params smc_epe{};
    LqrEpe::Params lqr_epe{};

    // The sliding surfaces designed for `robot` (Smc::Params::for_robot); the LQR gain set
    // stays the compiled-in one (lqr_gains.hpp), which a host runner replaces by
    // set_balance_gain().
    static Params for_robot(const RobotParams& robot);
    // The state feedback of lqr and of lqr-epe (one CARE design serves both).
    void set_balance_gain(const std::array<float, 4>& gain);
    // nullptr, or the mode whose params are bad on `robot`: "lqr", "smc", "smc_epe", "lqr_epe"
    // (that mode's Params::validate(robot) names the field).
    const char* validate(const RobotParams& robot) const;
  };

  // Every controller runs on `robot` (its model and wheel radius).
  Controllers(const RobotParams& robot, const Params& params)
      : lqr_(robot, params.lqr),
        smc_(robot, params.smc),
        smc_epe_(robot, params.smc_epe),
        lqr_epe_(robot, params.lqr_epe) {}
  void reset();
  ControllerOutput update(ControllerKind kind, const ControllerInput& in);

 private:
  Lqr lqr_;
  Smc smc_;
  SmcEpe smc_epe_;
  LqrEpe lqr_epe_;
};

}  // namespace twip
