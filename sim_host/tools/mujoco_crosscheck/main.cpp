// Prints the passive cross-check table of sim_host/mujoco/README.md: the planar plant and
// the MuJoCo plant released from a tilt with zero torque on flat ground and a 10 deg ramp,
// a replayed torque sequence, and the MuJoCo plant against itself at half the timestep.
//   mujoco_crosscheck [RUN.csv]   (RUN.csv: a run log whose tau_applied_nm is replayed)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "sim_host/mujoco/passive_release.hpp"
#include "sim_host/plant/sensors/sensor_suite.hpp"
#include "sim_host/scenario/scenario_loader.hpp"
#include "sim_host/sil/scenario_run.hpp"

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

// The firmware (lqr-epe) on slope-updown's robot, sensors and seed, but on flat ground
// with a 3D feature, on the free-body MuJoCo plant: 10 s at 0.3 m/s.
void row3d(const char* name, const Scenario& base, const MujocoParams& p) {
  Scenario s = base;
  s.plant.model = DynamicsModel::kMujoco;
  s.plant.terrain = TerrainSpec{};
  s.plant.mujoco = p;
  s.controller = twip::ControllerKind::kLqrEpe;
  s.run.duration_s = 10.0;
  const std::unique_ptr<SimPlant> plant = make_sim_plant(s.plant, s.initial.x_m, s.initial_state());
  SensorSuite sensors(s.sensors, s.run.seed);
  const TickController ctl = scenario_controller(s);
  double max_roll = 0.0, max_yaw = 0.0, max_y = 0.0, max_tilt = 0.0, sq = 0.0;
  int n = 0;
  bool fell = false;
  while (plant->time_s() < s.run.duration_s - 1e-9) {
    const PlantState x = plant->state();
    const PlantKinematics kin = plant->kinematics();
    const TickDecision d = ctl(sensors.update(x, kin, plant->body_motion()), plant->time_s(), x, kin);
    if (d.hold) continue;
    plant->step(d.tau_nm);
    const Pose3d q = *plant->pose3d();
    max_roll = std::max(max_roll, std::fabs(q.roll_rad - p.cross_slope_rad));
    max_yaw = std::max(max_yaw, std::fabs(q.yaw_rad));
    max_y = std::max(max_y, std::fabs(q.y_m));
    max_tilt = std::max(max_tilt, std::fabs(x.theta_b));
    if (plant->time_s() >= 2.0) {
      const double e = s.plant.robot.r * x.theta_w - d.pos_ref_m;
      sq += e * e;
      ++n;
    }
    if (std::fabs(plant->state().theta_b) >= kFallTiltRad) {
      fell = true;
      break;
    }
  }
  std::printf("| %s | %s | %.2f | %.4f | %.4f | %.4f | %.4f |\n", name, fell ? "FELL" : "no", plant->time_s(),
              max_roll, max_yaw, max_y, n ? std::sqrt(sq / n) : 0.0);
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
  const Scenario base = load_scenario(TWIP_SCENARIO_DIR "/slope-updown.toml");
  std::printf("\n| 3D ground (free body, lqr-epe, 0.3 m/s, 10 s) | fell | t (s) | max roll disturbance (rad) | max |yaw| (rad) | max |y| (m) | rms pos err after 2 s (m) |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  MujocoParams p;
  p.free_body = true;
  row3d("flat", base, p);
  MujocoParams cross = p;
  cross.cross_slope_rad = 10.0 * 3.14159265358979323846 / 180.0;
  row3d("10 deg cross slope", base, cross);
  MujocoParams bump = p;
  bump.bump_height_m = 0.03;
  bump.bump_x_m = 1.0;
  row3d("3 cm bump under the left wheel at x = 1 m", base, bump);
  return 0;
}
