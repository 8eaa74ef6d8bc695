#pragma once
// Plain-data descriptions of a plant: what a scenario file sets and the plant is built from.

#include <string>
#include <vector>

#include "firmware/model/robot_params.hpp"
#include "sim_host/mujoco/mujoco_params.hpp"

namespace twip::sim {

using PlantRobotParams = twip::RobotParamsT<double>;

enum class TerrainKind { kFlat, kHarmonic, kPiecewise };

// One term of the harmonic series of eq (11): amplitude * cos|sin(2 pi x / wavelength + phase).
struct HarmonicTerm {
  bool is_sin = false;
  double amplitude_m = 0.0;
  double wavelength_m = 1.0;
  double phase_rad = 0.0;
};

struct TerrainSpec {
  TerrainKind kind = TerrainKind::kFlat;
  double flat_slope_rad = 0.0;               // kFlat: a constant ramp (0 = level ground)
  double a0_m = 0.0;                         // kHarmonic: constant term (z = a0/2 + sum, eq 11)
  std::vector<HarmonicTerm> terms;           // kHarmonic
  std::vector<std::pair<double, double>> points;  // kPiecewise: corners (x, z) in m, x increasing
  double alpha_max_rad = 0.6109;             // 35 deg: eq (12)/(13) slope bound checked on load
};

enum class DynamicsModel {
  kTerrain,  // wheel centre on the offset curve of z(x), with the curvature term and corner events
  kPaper,    // the paper's eq (1)-(2) with the slope under the wheel, no curvature term
  kMujoco,   // the MuJoCo rigid-body plant on 3D ground (sim_host/mujoco/README.md)
};

struct MotorParams {
  double torque_limit_nm = 19.0;   // per motor, saturation of the applied torque
  double lag_tau_s = 0.0;          // first-order torque lag time constant (0 = none)
  double coulomb_nm = 0.0;         // Coulomb friction torque per motor, opposing dphi/dt
  double coulomb_width_radps = 0.05;  // friction = coulomb tanh(dphi / width): no chatter at rest
};

struct PlantConfig {
  PlantRobotParams robot{};
  DynamicsModel model = DynamicsModel::kTerrain;
  TerrainSpec terrain{};
  MotorParams motor{};
  int substeps = 1;                // RK4 substeps per tick (convergence study: plant/README.md)
  double tick_s = 0.001;           // control tick; torque is held over it
  MujocoParams mujoco{};           // kMujoco only: 3D robot, engine settings, 3D ground
};

}  // namespace twip::sim
