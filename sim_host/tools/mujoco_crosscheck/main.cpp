// Prints the passive cross-check table of sim_host/mujoco/README.md: the planar plant and
// the MuJoCo plant released from a tilt with zero torque on flat ground and a 10 deg ramp,
// a replayed torque sequence, and the MuJoCo plant against itself at half the timestep.
//   mujoco_crosscheck [RUN.csv]   (RUN.csv: a run log whose tau_applied_nm is replayed)
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "sim_host/mujoco/passive_release.hpp"

using namespace twip::sim;

namespace {

void row(const char* name, const PlantConfig& a, const PlantConfig& b, const PlantState& s0,
         const std::vector<std::array<double, 2>>& tau = {}) {
  const PlantComparison c = compare_plants(a, b, 0.0, s0, 1000, tau);
  std::printf("| %s | %.3f | %.4f / %.4f | %.2e | %.4f / %.4f | %.2e |\n", name, c.ticks * a.tick_s,
              c.end_theta_b_a_rad, c.end_theta_b_b_rad, c.max_dtheta_b_rad, c.end_theta_w_a_rad,
              c.end_theta_w_b_rad, c.max_dtheta_w_rad);
}

std::vector<std::array<double, 2>> replay(const char* path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::array<double, 2>> tau;
  while (std::getline(in, line) && tau.size() < 1000) {
    std::stringstream ss(line);
    std::string cell;
    for (int i = 0; i <= 9 && std::getline(ss, cell, ','); ++i)
      if (i == 9) tau.push_back({0.5 * std::stod(cell), 0.5 * std::stod(cell)});
  }
  return tau;
}

}  // namespace

int main(int argc, char** argv) {
  PlantConfig planar;
  PlantConfig mj = planar;
  mj.model = DynamicsModel::kMujoco;
  PlantConfig mj_half = mj;
  mj_half.mujoco.timestep_s *= 0.5;
  mj_half.mujoco.solver_tolerance *= 1.0;
  const PlantState tilt{0.0, 0.05, 0.0, 0.0};
  std::printf("| case | t (s) | theta_b end a / b (rad) | max diff theta_b | theta_w end a / b (rad) | max diff theta_w |\n");
  std::printf("|---|---|---|---|---|---|\n");
  row("flat, tilt 0.05, planar vs MuJoCo", planar, mj, tilt);
  PlantConfig ramp = planar;
  ramp.terrain.flat_slope_rad = 10.0 * 3.14159265358979323846 / 180.0;
  PlantConfig mj_ramp = mj;
  mj_ramp.terrain = ramp.terrain;
  row("10 deg ramp, tilt 0.05, planar vs MuJoCo", ramp, mj_ramp, tilt);
  row("flat, MuJoCo dt 0.5 ms vs 0.25 ms", mj, mj_half, tilt);
  PlantConfig mj_half_ramp = mj_half;
  mj_half_ramp.terrain = ramp.terrain;
  row("10 deg ramp, MuJoCo dt 0.5 ms vs 0.25 ms", mj_ramp, mj_half_ramp, tilt);
  if (argc > 1) {
    const auto tau = replay(argv[1]);
    row("replayed torques (flat), planar vs MuJoCo", planar, mj, PlantState{}, tau);
    row("replayed torques (flat), MuJoCo dt vs dt/2", mj, mj_half, PlantState{}, tau);
  }
  return 0;
}
