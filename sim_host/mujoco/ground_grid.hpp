#pragma once
// The scenario's ground as MuJoCo gets it: a plane (flat ground, a ramp and/or a cross
// slope) or height fields sampled from z(x, y) = the sagittal profile of TerrainSpec
// extruded across the track, plus the cross slope and the one-wheel bump of MujocoParams.
//
// A height field is one strip per wheel, centred on the wheel's track: MuJoCo collides a
// convex geom with each triangular prism of the field, and two wheels on one field sit on
// differently split cells, so equal torques turn the robot (seen: 0.16 rad of yaw in 2 s on
// paper-sine). On strips each wheel sees the same prisms and the robot runs straight.

#include <array>
#include <vector>

#include "sim_host/mujoco/mujoco_params.hpp"
#include "sim_host/plant/plant_config.hpp"

namespace twip::sim {

struct GroundStrip {
  double y_m = 0.0;        // centre line of the strip (a wheel's track)
  std::vector<double> z_m; // z[row * ncol + col] (MuJoCo's layout: rows along y, columns along x)
};

struct GroundGrid {
  bool plane = true;             // a plane through the origin (no height field)
  double slope_rad = 0.0;        // plane: slope along x (uphill in +x)
  double cross_slope_rad = 0.0;  // plane: slope along y (uphill in +y)
  // Height fields: ncol samples along x from x0_m step dx_m, nrow across y in
  // [y - half_width, y + half_width] of each strip; left strip first.
  int nrow = 0;
  int ncol = 0;
  double x0_m = 0.0;
  double dx_m = 0.0;
  double half_width_m = 0.0;
  std::array<GroundStrip, 2> strips{};
};

// Height of the ground at (x, y) as the spec and the 3D features describe it.
double ground_height(const TerrainSpec& terrain, const MujocoParams& p, double track_m, double x_m, double y_m);

// The ground for a run from start_x_m: a plane when nothing varies but constant slopes,
// else strips over x in [start - margin, start + reach + margin] and the terrain's points.
GroundGrid ground_grid(const TerrainSpec& terrain, const MujocoParams& p, double track_m, double start_x_m);

}  // namespace twip::sim
