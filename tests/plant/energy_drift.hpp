#pragma once
// The energy-conservation measure shared by the plant's energy tests.

#include <algorithm>
#include <cmath>

#include "sim_host/plant/twip_plant.hpp"

namespace twip::test {

// Max |E(t) - E(0)| / |E(0)| over `ticks` ticks with no torque.
inline double relative_energy_drift(const sim::PlantConfig& c, double x0, const sim::PlantState& s0, int ticks) {
  sim::TwipPlant plant(c, x0, s0);
  const double e0 = plant.energy_j();
  double worst = 0.0;
  for (int i = 0; i < ticks; ++i) {
    plant.step({0.0, 0.0});
    worst = std::max(worst, std::fabs(plant.energy_j() - e0));
  }
  return worst / std::fabs(e0);
}

}  // namespace twip::test
