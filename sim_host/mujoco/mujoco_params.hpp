#pragma once
// What the MuJoCo plant needs beyond the planar robot and terrain (sim_host/mujoco/README.md
// justifies each default): the robot's third dimension, the engine settings, and ground
// features the planar model cannot hold. Plain data, no MuJoCo types, so a scenario can
// carry it in a build without libmujoco.

#include <cmath>

namespace twip::sim {

struct MujocoParams {
  // The chassis joint. Sagittal: slide x, slide z and pitch (no roll, yaw or side motion),
  // the planar plant's degrees of freedom with MuJoCo's contact (softness, slip, lift-off).
  // Free: a 6-dof body (roll, yaw, side motion); the firmware's yaw-rate loop holds the
  // heading against gravity's turning moment on a cross slope (README.md, 3D grounds).
  bool free_body = false;

  // Robot geometry the planar parameters do not have (the wheels sit at the robot's track_m,
  // the body's yaw inertia is its I_bz).
  double wheel_width_m = 0.05;      // m, tyre width (contact line length across the wheel)
  double body_roll_inertia = 3.004; // kg m^2, body about its CoM, forward axis (~ I_b: tall box)

  // Engine.
  double timestep_s = 0.0005;       // s, MuJoCo step: 2 per 1 ms control tick
  double solref_timeconst_s = 0.004;// s, contact spring-damper time constant (>= 2 timesteps)
  double solref_dampratio = 1.0;    // critical damping: no bounce on a plastic-like contact
  double solimp_dmin = 0.95;        // contact impedance at zero penetration
  double solimp_dmax = 0.99;        // contact impedance at solimp_width penetration
  double solimp_width_m = 0.001;    // m, penetration over which impedance goes dmin -> dmax
  double friction = 1.0;            // tyre-ground sliding friction coefficient (rubber on concrete)
  int solver_iterations = 50;       // Newton iterations per step (converges in a few)
  double solver_tolerance = 1e-10;  // Newton stop tolerance

  // Height field of non-flat grounds.
  double grid_dx_m = 0.01;          // m, spacing along x (the sagittal profile's resolution)
  double ground_margin_m = 3.0;     // m, ground behind the start and beyond the reach
  double ground_reach_m = 20.0;     // m, ground ahead of the start (a 48 s run at 0.3 m/s: 14.4 m)

  // 3D ground features (0 = none): a cross slope (left side up for > 0) and a bump under
  // the left wheel (cosine hump of this height and length along x, centred at bump_x_m,
  // over y > track/4).
  double cross_slope_rad = 0.0;
  double bump_height_m = 0.0;
  double bump_length_m = 0.3;       // m, along x
  double bump_x_m = 1.0;            // m, centre of the bump
  double grid_dy_m = 0.02;          // m, spacing across when the ground varies across (bump)

  // nullptr, or the name of the first bad field.
  const char* validate() const {
    auto pos = [](double v) { return v > 0.0 && std::isfinite(v); };
    if (!pos(wheel_width_m)) return "wheel_width_m";
    if (!pos(body_roll_inertia)) return "body_roll_inertia";
    if (!pos(timestep_s) || timestep_s > 0.01) return "timestep_s";
    if (!pos(solref_timeconst_s) || solref_timeconst_s < 2.0 * timestep_s) return "solref_timeconst_s";
    if (!pos(solref_dampratio)) return "solref_dampratio";
    if (!(solimp_dmin > 0.0 && solimp_dmin <= solimp_dmax && solimp_dmax < 1.0)) return "solimp_dmin";
    if (!pos(solimp_width_m)) return "solimp_width_m";
    if (!pos(friction)) return "friction";
    if (solver_iterations < 1 || solver_iterations > 1000) return "solver_iterations";
    if (!pos(solver_tolerance)) return "solver_tolerance";
    if (!pos(grid_dx_m) || grid_dx_m > 0.1) return "grid_dx_m";
    if (!pos(ground_margin_m)) return "ground_margin_m";
    if (!pos(ground_reach_m) || ground_reach_m > 1000.0) return "ground_reach_m";
    if (!std::isfinite(cross_slope_rad) || std::fabs(cross_slope_rad) > 0.6) return "cross_slope_rad";
    if (!(bump_height_m >= 0.0) || bump_height_m > 0.2) return "bump_height_m";
    if (!pos(bump_length_m)) return "bump_length_m";
    if (!std::isfinite(bump_x_m)) return "bump_x_m";
    if (!pos(grid_dy_m) || grid_dy_m > 0.2) return "grid_dy_m";
    return nullptr;
  }
};

}  // namespace twip::sim
