#pragma once
// The robot as a MuJoCo rigid-body model (mjcf_model.hpp) on the scenario's ground, behind
// the SimPlant seam: per-motor torques in, the planar state the sensor models read out.
//
// Planar state from the 3D one (heading frame h = the body's forward axis projected on
// the ground plane, rotated by the yaw psi):
//   theta_b  = atan2(e_z . h, e_z . up)        e_z: the body's up axis in the world
//   dtheta_b = body-frame angular rate about the axle (what a pitch gyro reads)
//   theta_w  = theta_b + mean of the two hinge angles (so phi = theta_w - theta_b, as the
//              encoders count it); r theta_w is the rolled distance, not the travelled
//              one when a wheel slips: that is Pose3d::travel_m, the run's position truth
//   x, z     = the axle centre; alpha = the slope along h of the mean contact normal
//   plane_x, plane_y = the axle centre's world x from its start and world y: the track it
//              really drove (the planar plant integrates r dtheta_w along its heading)
//   ddtheta_*, axle acceleration = velocity change over the tick / tick (the planar plant's
//              last-substep average at N = 1)
// Motors: saturation and first-order lag as the planar plant, then MuJoCo's motor actuator
// on each hinge (the body gets the reaction). Coulomb friction is the hinge's frictionloss.
// IMU truth (body_motion()): the chassis's 3-axis body rate and the axle's specific force,
// so the sensor model sees roll, yaw x roll on the pitch axis and lateral acceleration.

#include <memory>

#include "sim_host/mujoco/sim_plant.hpp"

namespace twip::sim {

// The chassis frame (axle centre) in the world, from qpos/qvel (xpos and xquat are stale
// after mj_step): position, quaternion (w, x, y, z), linear velocity (world) and angular
// velocity (body frame).
struct ChassisMotion {
  std::array<double, 3> pos, vel, omega;
  std::array<double, 4> quat;
};

class MujocoPlant final : public SimPlant {
 public:
  // Throws std::invalid_argument with a one-line reason (bad config, MuJoCo's compile error).
  MujocoPlant(const PlantConfig& config, double initial_contact_x_m, const PlantState& initial);
  ~MujocoPlant() override;
  MujocoPlant(const MujocoPlant&) = delete;
  MujocoPlant& operator=(const MujocoPlant&) = delete;

  void step(const std::array<double, 2>& tau_cmd_nm) override;
  const PlantState& state() const override { return state_; }
  const PlantKinematics& kinematics() const override { return kin_; }
  double time_s() const override;
  const std::array<double, 2>& applied_torque_nm() const override { return applied_nm_; }
  double energy_j() const override;
  std::vector<ContactEvent> events() const override { return {}; }
  std::optional<Pose3d> pose3d() const override { return pose_; }
  // The chassis's body-frame rate (the current state's, what MuJoCo's gyro reads there), its
  // change and the axle's specific force (velocity change over the tick, as the planar
  // plant's accelerations), for the IMU model.
  std::optional<BodyMotion> body_motion() const override { return body_; }

  // Compiled model facts for tests: total mass of bodies (kg), and a body's mass, CoM in
  // its frame and diagonal inertia.
  struct BodyInertia {
    double mass_kg;
    std::array<double, 3> com_m;
    std::array<double, 3> inertia;
    std::array<double, 3> pos_m;  // the body's frame in its parent's
  };
  BodyInertia body(const char* name) const;
  // MuJoCo's own IMU sensors at the site (gyro rad/s, accelerometer m/s^2, body axes), as
  // of the start of the last MuJoCo step.
  std::array<double, 3> mj_gyro() const;
  std::array<double, 3> mj_accel() const;

 private:
  struct Mj;
  ChassisMotion chassis() const;
  void read_state(const std::array<double, 4>& v0);
  std::array<double, 4> velocities() const;  // axle vx, vz (heading frame), dtheta_b, dtheta_w

  PlantConfig config_;
  std::unique_ptr<Mj> mj_;
  int steps_per_tick_ = 1;
  double lag_factor_ = 1.0;
  std::array<double, 2> lagged_nm_{};
  std::array<double, 2> applied_nm_{};
  PlantState state_{};
  PlantKinematics kin_{};
  Pose3d pose_{};
  // Each wheel's ground strip across y, [lo, hi] (left, right); infinite on a plane.
  std::array<std::array<double, 2>, 2> strip_y_m_{};
  double start_x_m_ = 0.0;  // the axle's x at the start: plane_x_m counts from it
  double travel_m_ = 0.0;   // Pose3d::travel_m, summed over MuJoCo's steps
  BodyMotion body_{};
  ChassisMotion last_chassis_{};  // at the previous read_state, for the tick's changes
};

}  // namespace twip::sim
