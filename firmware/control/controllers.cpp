#include "firmware/control/controllers.hpp"

namespace twip {

Controllers::Params Controllers::Params::for_robot(const RobotParams& robot) {
  Params p;
  p.smc = Smc::Params::for_robot(robot);
  p.smc_epe = SmcEpe::Params::for_robot(robot);
  return p;
}

void Controllers::Params::set_balance_gain(const std::array<float, 4>& gain) {
  lqr.gain = gain;
  lqr_epe.gain = gain;
}

const char* Controllers::Params::validate(const RobotParams& robot) const {
  if (lqr.validate(robot) != nullptr) return "lqr";
  if (smc.validate(robot) != nullptr) return "smc";
  if (smc_epe.validate(robot) != nullptr) return "smc_epe";
  if (lqr_epe.validate(robot) != nullptr) return "lqr_epe";
  return nullptr;
}

void Controllers::reset() {
  lqr_.reset();
  smc_.reset();
  smc_epe_.reset();
  lqr_epe_.reset();
}

ControllerOutput Controllers::update(ControllerKind kind, const ControllerInput& in) {
  switch (kind) {
    case ControllerKind::kLqr:
      return lqr_.update(in);
    case ControllerKind::kSmc:
      return smc_.update(in);
    case ControllerKind::kSmcEpe:
      return smc_epe_.update(in);
    case ControllerKind::kLqrEpe:
      return lqr_epe_.update(in);
  }
  ControllerOutput out;
  out.status = ControllerStatus::kUnknownKind;
  return out;
}

}  // namespace twip
