#include "sim_host/scenario/scenario.hpp"

namespace twip::sim {

PlantState Scenario::initial_state() const {
  PlantState s;
  s.theta_b = initial.theta_b_rad;
  s.dtheta_b = initial.dtheta_b_radps;
  s.theta_w = 0.0;
  s.dtheta_w = initial.speed_mps / plant.robot.r;
  return s;
}

}  // namespace twip::sim
