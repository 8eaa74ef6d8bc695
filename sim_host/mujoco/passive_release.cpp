#include "sim_host/mujoco/passive_release.hpp"

#include <algorithm>
#include <cmath>

namespace twip::sim {

PlantComparison compare_plants(const PlantConfig& a, const PlantConfig& b, double contact_x_m,
                               const PlantState& initial, int ticks,
                               const std::vector<std::array<double, 2>>& tau) {
  const std::unique_ptr<SimPlant> pa = make_sim_plant(a, contact_x_m, initial);
  const std::unique_ptr<SimPlant> pb = make_sim_plant(b, contact_x_m, initial);
  PlantComparison c;
  for (int k = 0; k < ticks; ++k) {
    const std::array<double, 2> u = static_cast<std::size_t>(k) < tau.size() ? tau[static_cast<std::size_t>(k)]
                                                                               : std::array<double, 2>{};
    pa->step(u);
    pb->step(u);
    const PlantState& sa = pa->state();
    const PlantState& sb = pb->state();
    c.max_dtheta_b_rad = std::max(c.max_dtheta_b_rad, std::fabs(sa.theta_b - sb.theta_b));
    c.max_dtheta_w_rad = std::max(c.max_dtheta_w_rad, std::fabs(sa.theta_w - sb.theta_w));
    c.end_theta_b_a_rad = sa.theta_b;
    c.end_theta_b_b_rad = sb.theta_b;
    c.end_theta_w_a_rad = sa.theta_w;
    c.end_theta_w_b_rad = sb.theta_w;
    c.ticks = k + 1;
    if (std::fabs(sa.theta_b) > 1.2 || std::fabs(sb.theta_b) > 1.2) break;
  }
  return c;
}

}  // namespace twip::sim
