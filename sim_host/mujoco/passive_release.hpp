#pragma once
// The passive cross-check of two plants: the robot released at rest from a tilt with zero
// torque (or replaying a torque sequence), both plants stepped side by side, pitch and
// wheel angle compared tick by tick (sim_host/mujoco/README.md, "Cross-check").

#include <array>
#include <vector>

#include "sim_host/mujoco/sim_plant.hpp"

namespace twip::sim {

struct PlantComparison {
  double max_dtheta_b_rad = 0.0;  // largest |theta_b difference| over the run
  double max_dtheta_w_rad = 0.0;  // largest |theta_w difference|
  double end_theta_b_a_rad = 0.0; // plant a's theta_b at the end
  double end_theta_b_b_rad = 0.0;
  double end_theta_w_a_rad = 0.0;
  double end_theta_w_b_rad = 0.0;
  int ticks = 0;
};

// Steps both configs' plants (make_sim_plant) from the same contact x and state for `ticks`
// ticks with tau[k] (per-motor; zero beyond the sequence), stopping early when either tilts
// past 1.2 rad.
PlantComparison compare_plants(const PlantConfig& a, const PlantConfig& b, double contact_x_m,
                               const PlantState& initial, int ticks,
                               const std::vector<std::array<double, 2>>& tau = {});

}  // namespace twip::sim
