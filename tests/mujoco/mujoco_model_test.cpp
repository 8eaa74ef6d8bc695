#include <doctest/doctest.h>

#include "sim_host/mujoco/mujoco_plant.hpp"

using namespace twip::sim;

TEST_CASE("GIVEN the paper's robot WHEN compiled to MuJoCo THEN masses, centre of mass and pitch inertias are the robot's") {
  PlantConfig c;
  c.model = DynamicsModel::kMujoco;
  c.robot.m_b = 27.5;  // not the default, so a hard-coded model would fail
  c.robot.I_bz = 0.71;
  c.robot.track_m = 0.55;
  const MujocoPlant plant(c, 0.0, PlantState{});
  const auto body = plant.body("chassis");
  CHECK(body.mass_kg == doctest::Approx(27.5).epsilon(1e-12));
  CHECK(body.com_m[0] == doctest::Approx(0.0));
  CHECK(body.com_m[2] == doctest::Approx(c.robot.l_c).epsilon(1e-12));
  CHECK(body.inertia[1] == doctest::Approx(c.robot.I_b).epsilon(1e-12));
  CHECK(body.inertia[0] == doctest::Approx(c.mujoco.body_roll_inertia).epsilon(1e-12));
  CHECK(body.inertia[2] == doctest::Approx(c.robot.I_bz).epsilon(1e-12));
  // the wheels on hinges at the robot's track
  CHECK(plant.body("wheel_left").pos_m[1] == doctest::Approx(0.5 * c.robot.track_m).epsilon(1e-12));
  CHECK(plant.body("wheel_right").pos_m[1] == doctest::Approx(-0.5 * c.robot.track_m).epsilon(1e-12));
  for (const char* w : {"wheel_left", "wheel_right"}) {
    const auto wheel = plant.body(w);
    CHECK(wheel.mass_kg == doctest::Approx(0.5 * c.robot.m_w).epsilon(1e-12));
    CHECK(wheel.inertia[1] == doctest::Approx(0.5 * c.robot.I_w).epsilon(1e-12));
  }
}

TEST_CASE("GIVEN the robot at rest upright on flat ground WHEN it starts THEN the axle is one wheel radius up and the state is the planar one") {
  PlantConfig c;
  c.model = DynamicsModel::kMujoco;
  MujocoPlant plant(c, 0.0, PlantState{0.0, 0.1, 0.0, 0.0});
  CHECK(plant.kinematics().z_m == doctest::Approx(c.robot.r).epsilon(1e-6));
  CHECK(plant.state().theta_b == doctest::Approx(0.1).epsilon(1e-12));
  CHECK(plant.state().theta_w == doctest::Approx(0.0).scale(1.0).epsilon(1e-12));
  // After settling into the contact (0.004 s time constant) the penetration is sub-millimetre.
  for (int k = 0; k < 50; ++k) plant.step({0.0, 0.0});
  CHECK(plant.kinematics().z_m == doctest::Approx(c.robot.r).epsilon(0.01));
  CHECK(plant.pose3d()->contacts >= 2);
}

TEST_CASE("GIVEN a torque command beyond the motor limit WHEN stepped THEN the applied torque is the limit") {
  PlantConfig c;
  c.model = DynamicsModel::kMujoco;
  MujocoPlant plant(c, 0.0, PlantState{});
  plant.step({40.0, -40.0});
  CHECK(plant.applied_torque_nm()[0] == doctest::Approx(19.0));
  CHECK(plant.applied_torque_nm()[1] == doctest::Approx(-19.0));
}
