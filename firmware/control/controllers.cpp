#include "firmware/control/controllers.hpp"

namespace twip {

Controllers::Params Controllers::Params::for_robot(const RobotParams& robot) {
  Params p;
  p.lqr.wheel_radius_m = robot.r;
  p.smc.robot = robot;
  p.smc_epe.smc.robot = robot;
  p.smc_epe_plus = SmcEpePlus::Params::for_robot(robot);
  return p;
}

const char* Controllers::Params::validate() const {
  if (const char* bad = lqr.validate()) return bad;
  if (const char* bad = smc.validate()) return bad;
  if (const char* bad = smc_epe.validate()) return bad;
  return smc_epe_plus.validate();
}

void Controllers::reset() {
  lqr_.reset();
  smc_.reset();
  smc_epe_.reset();
  smc_epe_plus_.reset();
}

ControllerOutput Controllers::update(ControllerKind kind, const ControllerInput& in) {
  switch (kind) {
    case ControllerKind::kLqr:
      return lqr_.update(in);
    case ControllerKind::kSmc:
      return smc_.update(in);
    case ControllerKind::kSmcEpe:
      return smc_epe_.update(in);
    case ControllerKind::kSmcEpePlus:
      return smc_epe_plus_.update(in);
  }
  ControllerOutput out;
  out.status = ControllerStatus::kUnknownKind;
  return out;
}

}  // namespace twip
