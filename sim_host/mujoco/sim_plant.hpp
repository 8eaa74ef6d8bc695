#pragma once
// The narrow seam between a run loop and the physics it drives: the planar TwipPlant or the
// MuJoCo plant, chosen by PlantConfig::model. Both report the planar state and kinematics
// the sensor models and the run log read (DESIGN.md section 3); the MuJoCo plant also has a
// third dimension (pose3d()).

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "sim_host/plant/body_motion.hpp"
#include "sim_host/plant/plant_config.hpp"
#include "sim_host/plant/plant_state.hpp"
#include "sim_host/plant/twip_plant.hpp"

namespace twip::sim {

// What a 3D plant has beyond the sagittal plane.
struct Pose3d {
  double y_m = 0.0;         // axle centre, world y (left positive)
  double roll_rad = 0.0;    // body roll, positive = left side up (rotation about forward x)
  double yaw_rad = 0.0;     // heading of the body's forward axis from world x
  double droll_radps = 0.0; // body-frame angular rate about forward x
  double dyaw_radps = 0.0;  // body-frame angular rate about the body's up axis
  std::array<double, 2> wheel_z_m{};   // wheel centres' heights, left and right
  std::array<double, 2> wheel_y_m{};   // wheel centres' world y, left and right
  int contacts = 0;                    // wheel-ground contact points
  // The axle centre's signed path length in its wheels' plane (forward > 0), counted from
  // r theta_w at the start, and its rate: what r theta_w and r dtheta_w read while the wheels
  // roll without slip (the rolling wheel's centre moves at r times its absolute rate), less
  // what a wheel spinning in the air or skidding turns. The run's position and speed truth.
  double travel_m = 0.0;
  double travel_speed_mps = 0.0;
  // A wheel centre beyond the side of the ground the plant models (a height field's strip
  // is 0.45 track either side of its wheel's line, ground_grid.hpp; a plane has no side):
  // past it the wheel drops off the world, which is no fall of the controller's.
  bool off_ground_side = false;
};

class SimPlant {
 public:
  virtual ~SimPlant() = default;
  virtual void step(const std::array<double, 2>& tau_cmd_nm) = 0;
  virtual const PlantState& state() const = 0;
  virtual const PlantKinematics& kinematics() const = 0;
  virtual double time_s() const = 0;
  virtual const std::array<double, 2>& applied_torque_nm() const = 0;
  virtual double energy_j() const = 0;
  virtual std::vector<ContactEvent> events() const = 0;
  virtual std::optional<Pose3d> pose3d() const { return std::nullopt; }
  // A 3D plant's chassis motion, the IMU's truth (the planar plant's follows from state()).
  virtual std::optional<BodyMotion> body_motion() const { return std::nullopt; }
};

// True when this build has the MuJoCo plant (libmujoco found at configure time).
bool mujoco_available();

// The plant PlantConfig::model asks for. Throws std::invalid_argument with a one-line
// reason (also when the model is MuJoCo and the build has none).
std::unique_ptr<SimPlant> make_sim_plant(const PlantConfig& config, double initial_contact_x_m,
                                         const PlantState& initial);

}  // namespace twip::sim
