#pragma once
// The MJCF text of the robot on its ground, generated from the planar robot parameters and
// MujocoParams (sim_host/mujoco/README.md lists every element and why). A height field's
// elevations are not in the text: MuJoCo 2.2 takes them after compilation
// (mjcf_hfield_data), so the XML stays small.

#include <string>
#include <vector>

#include "sim_host/mujoco/ground_grid.hpp"
#include "sim_host/plant/plant_config.hpp"

namespace twip::sim {

// Names the plant looks up in the compiled model.
inline constexpr const char* kMjChassis = "chassis";
inline constexpr const char* kMjHingeLeft = "hinge_left";
inline constexpr const char* kMjHingeRight = "hinge_right";
inline constexpr const char* kMjGround = "ground";             // the plane
inline constexpr const char* kMjGroundLeft = "ground_left";    // height-field strips
inline constexpr const char* kMjGroundRight = "ground_right";
inline constexpr const char* kMjImuSite = "imu";

std::string mjcf_model(const PlantConfig& config, const GroundGrid& ground);

// The height field's vertical placement: MuJoCo stores elevations normalised to [0, 1]
// over size_z above the geom's z.
struct HfieldScale {
  double base_z_m = 0.0;  // geom z: the lowest elevation
  double size_z_m = 1.0;  // elevation range (> 0)
};
HfieldScale hfield_scale(const GroundStrip& strip);
// Normalised elevations in MuJoCo's row-major layout.
std::vector<float> mjcf_hfield_data(const GroundStrip& strip);

}  // namespace twip::sim
