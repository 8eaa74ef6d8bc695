#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "scenario_files.hpp"
#include "sim_host/scenario/scenario_loader.hpp"

using namespace twip::sim;
using twip::test::write_file;

TEST_CASE("the shipped paper-sine scenario loads as the paper's Sec IV-A") {
  // GIVEN sim_host/scenarios/paper-sine.toml
  const Scenario s = load_scenario(std::string(TWIP_SCENARIO_DIR) + "/paper-sine.toml");
  // THEN it is the two-term ground of eq (11) with the paper's amplitudes, wavelengths, phases
  CHECK(s.name == "paper-sine");
  REQUIRE(s.plant.terrain.kind == TerrainKind::kHarmonic);
  REQUIRE(s.plant.terrain.terms.size() == 2);
  const auto& t = s.plant.terrain.terms;
  CHECK_FALSE(t[0].is_sin);
  CHECK(t[0].amplitude_m == 0.1);
  CHECK(t[0].wavelength_m == 2.1);
  CHECK(t[0].phase_rad == 0.2);
  CHECK(t[1].is_sin);
  CHECK(t[1].amplitude_m == 0.2);
  CHECK(t[1].wavelength_m == 3.3);
  CHECK(t[1].phase_rad == 0.9);
  // AND the start and reference of the paper: x = 0, theta_b = 0.2 rad, 0.3 m/s
  CHECK(s.initial.x_m == 0.0);
  CHECK(s.initial.theta_b_rad == 0.2);
  CHECK(s.reference.speed_mps == 0.3);
  CHECK(s.controller == twip::ControllerKind::kSmcEpe);
  CHECK(s.run.duration_s > 0.0);
  // AND the defaults it does not override are the paper's robot and the sensor defaults
  CHECK(s.plant.robot.m_b == PlantRobotParams{}.m_b);
  CHECK(s.sensors.imu.gravity_mps2 == s.plant.robot.g);
}

TEST_CASE("the shipped paper-piecewise scenario loads the paper's corners p0..p5") {
  const Scenario s = load_scenario(std::string(TWIP_SCENARIO_DIR) + "/paper-piecewise.toml");
  REQUIRE(s.plant.terrain.kind == TerrainKind::kPiecewise);
  const std::vector<std::pair<double, double>> corners{{-1, 0}, {1, 0.2}, {3, -0.1}, {5, 0.3}, {9, -0.8}, {15, 1}};
  CHECK(s.plant.terrain.points == corners);
  // the start lies on the first segment
  CHECK(s.initial.x_m > -1.0);
  CHECK(s.initial.x_m < 1.0);
  CHECK(s.reference.speed_mps == 0.3);
}

TEST_CASE("optional tables override the robot, plant, motor and sensor defaults") {
  // GIVEN a scenario with every optional table set
  const std::string path = write_file("overrides.toml", std::string(twip::test::kGoodScenario) + R"(
[robot]
c_w = 0
m_b = 30.5
[plant]
model = "paper"
substeps = 8
[motor]
torque_limit = 10
lag = 0.005
coulomb = 0.2
coulomb_width = 0.1
[sensors]
noise = 0.5
gyro_bias = [0.0, 0.01, 0.0]
accel_bias = [0.1, 0.0, -0.1]
mount = [0.3, 0.02]
latency = 2
counts_per_rev = 4096
encoder_offset = 2147483600
)");
  const Scenario s = load_scenario(path);
  // THEN each value lands in its field (integers are accepted for floats)
  CHECK(s.plant.robot.c_w == 0.0);
  CHECK(s.plant.robot.m_b == 30.5);
  CHECK(s.plant.model == DynamicsModel::kPaper);
  CHECK(s.plant.substeps == 8);
  CHECK(s.plant.motor.torque_limit_nm == 10.0);
  CHECK(s.plant.motor.lag_tau_s == 0.005);
  CHECK(s.plant.motor.coulomb_nm == 0.2);
  CHECK(s.plant.motor.coulomb_width_radps == 0.1);
  CHECK(s.sensors.imu.gyro_noise_density == doctest::Approx(0.5 * 2.4435e-4));
  CHECK(s.sensors.wheel.velocity_noise_radps == doctest::Approx(0.5 * 0.02));
  CHECK(s.sensors.imu.gyro_bias_radps[1] == 0.01);
  CHECK(s.sensors.imu.accel_bias_mps2[2] == -0.1);
  CHECK(s.sensors.imu.mount_along_m == 0.3);
  CHECK(s.sensors.imu.mount_forward_m == 0.02);
  CHECK(s.sensors.imu.latency_ticks == 2);
  CHECK(s.sensors.wheel.counts_per_rev == 4096);
  CHECK(s.sensors.wheel.initial_count == 2147483600);
  // AND the initial state has theta_w = 0 and the path speed r dtheta_w given
  CHECK(s.initial_state().theta_b == 0.1);
  CHECK(s.initial_state().theta_w == 0.0);
}

TEST_CASE("controller kinds are recognised by name and round-trip") {
  for (const char* name : {"none", "lqr", "smc", "smc-epe", "lqr-epe"}) {
    const auto c = controller_from_name(name);
    REQUIRE(c.has_value());
    CHECK(std::string(controller_name(*c)) == name);
  }
  CHECK_FALSE(controller_from_name("pid").has_value());
}

TEST_CASE("GIVEN [plant.mujoco] keys WHEN loaded THEN the MuJoCo plant's body and 3D ground take them; a bad one names its key") {
  const std::string dir = TWIP_SCENARIO_DIR;
  const Scenario cross = load_scenario(dir + "/3d/cross-slope.toml");
  CHECK(cross.plant.model == DynamicsModel::kMujoco);
  CHECK(cross.plant.mujoco.free_body);
  CHECK(cross.plant.mujoco.cross_slope_rad == doctest::Approx(0.174533));
  const Scenario bump = load_scenario(dir + "/3d/bump.toml");
  CHECK(bump.plant.mujoco.bump_height_m == 0.03);
  CHECK(bump.plant.mujoco.bump_x_m == 1.0);
  const Scenario turn = load_scenario(dir + "/3d/turn-on-slope.toml");
  CHECK(turn.plant.terrain.flat_slope_rad == doctest::Approx(0.174533));
  CHECK(turn.reference.yaw_rate_radps == 0.3);
  std::string text = twip::test::kGoodScenario;
  std::string what;
  try {
    (void)parse_scenario(text + "\n[plant.mujoco]\ncross_slope = 1.2\n", "bad.toml");
  } catch (const ScenarioError& e) {
    what = e.what();
  }
  CHECK(what.find("key 'plant.mujoco.cross_slope'") != std::string::npos);
  what.clear();
  try {
    (void)parse_scenario(text + "\n[plant.mujoco]\nroll = 1\n", "bad.toml");
  } catch (const ScenarioError& e) {
    what = e.what();
  }
  CHECK(what.find("key 'plant.mujoco.roll'") != std::string::npos);
}
