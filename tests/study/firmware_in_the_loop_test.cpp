// The firmware in the loop: the scenario configures the firmware the way the plant is built,
// and the boot protocol holds the robot until BALANCE.

#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "firmware/control/lqr_gains.hpp"
#include "firmware/control/sliding_surface.hpp"
#include "sim_host/plant/sensors/sensor_suite.hpp"
#include "sim_host/plant/twip_plant.hpp"
#include "sim_host/scenario/scenario_loader.hpp"
#include "sim_host/sil/firmware_in_the_loop.hpp"
#include "sim_host/sil/scenario_run.hpp"
#include "sim_host/tools/lqr_design/lqr_design.hpp"

using namespace twip::sim;

namespace {

const char* kFlat = R"([terrain]
kind = "flat"
[initial]
x = 0
theta_b = 0.2
[reference]
speed = 0.3
[controller]
kind = "lqr"
[run]
duration = 3.0
seed = 4
[motor]
torque_limit = 12.5
[sensors]
counts_per_rev = 4096
)";

}  // namespace

TEST_CASE("the scenario's encoder resolution and torque limit reach the firmware through the protocol params") {
  const Scenario s = parse_scenario(kFlat, "flat.toml");
  const FirmwareInTheLoop::Params p = FirmwareInTheLoop::Params::for_scenario(s, twip::ControllerKind::kLqr);
  CHECK(p.validate() == nullptr);
  CHECK(p.motors.left.encoder_cpr == 4096);
  CHECK(p.loop.odometry.counts_per_rev == 4096);
  CHECK(p.loop.allocator.max_torque_nm == 12.5f);
  CHECK(p.command.controller == twip::ControllerKind::kLqr);
  CHECK(p.command.target_speed_mps == 0.3f);
  // AND the sensor model's default is the protocol's 8192, so a default scenario agrees too
  CHECK(SensorSuite::Params{}.wheel.counts_per_rev == 8192);
}

TEST_CASE("the firmware's robot gets its own LQR design and sliding surface; the paper's robot the compiled-in ones") {
  // GIVEN the paper's robot (no [robot] table)
  const FirmwareInTheLoop::Params paper =
      FirmwareInTheLoop::Params::for_scenario(parse_scenario(kFlat, "flat.toml"), twip::ControllerKind::kLqr);
  // THEN the compiled-in gain set and the paper's surface
  CHECK(paper.loop.controllers.lqr.gain == twip::lqr_gains::kGain);
  CHECK(paper.loop.controllers.smc.c2 == 6.0f);
  // GIVEN a 20 % heavier body told to the firmware
  const Scenario heavy = parse_scenario(std::string(kFlat) + "[robot]\nm_b = 31.5516\n", "heavy.toml");
  const FirmwareInTheLoop::Params p = FirmwareInTheLoop::Params::for_scenario(heavy, twip::ControllerKind::kLqr);
  const twip::RobotParams robot = heavy.firmware_robot.as<float>();
  // THEN lqr and lqr-epe run the CARE design for it, not the paper's K
  CHECK(p.loop.controllers.lqr.gain == twip::lqr::balance_gain_for(robot));
  CHECK(p.loop.controllers.lqr.gain[0] > 1.01f * twip::lqr_gains::kGain[0]);
  CHECK(p.loop.controllers.lqr_epe.gain == p.loop.controllers.lqr.gain);
  // AND smc and smc-epe the surface with the paper's zero dynamics on it
  CHECK(p.loop.controllers.smc.c2 == twip::surface_for_robot(robot).c2);
  CHECK(p.loop.controllers.smc_epe.smc.c2 == twip::surface_for_robot(robot).c2);
  CHECK(p.loop.controllers.smc.c2 < 6.0f);
  CHECK(p.validate() == nullptr);
}

TEST_CASE("a robot no surface with the paper's zero dynamics can steer is refused naming the field and the limit") {
  // GIVEN a body with I_b = 20 kg m^2: the surface with the paper's zero dynamics has c2 = 19.9,
  // and c g-hat changes sign at 22.9 deg of tilt
  const Scenario s = parse_scenario(std::string(kFlat) + "[robot]\nI_b = 20\n", "slow.toml");
  // WHEN the firmware is configured for it THEN one error names gains.c2, the tilt and the margin
  std::string what;
  try {
    (void)FirmwareInTheLoop::Params::for_scenario(s, twip::ControllerKind::kLqr);
  } catch (const ScenarioError& e) {
    what = e.what();
  }
  CHECK(what.find("slow.toml: [robot]: gains.c2 = 19.86: c g-hat is singular at 22.87 deg of tilt, inside "
                  "min_singular_tilt 30 deg") != std::string::npos);
}

TEST_CASE("the robot is held until the supervisor enters BALANCE, then released for good") {
  const Scenario s = parse_scenario(kFlat, "flat.toml");
  FirmwareInTheLoop fw{s, FirmwareInTheLoop::Params::for_scenario(s, twip::ControllerKind::kLqr)};
  TwipPlant plant(s.plant, s.initial.x_m, s.initial_state());
  SensorSuite sensors(s.sensors, 1);
  int held = 0;
  int ready_at = -1;  // the first tick whose output said a press arms
  TickDecision d{};
  for (; held < 3000; ++held) {
    d = fw.step(sensors.update(plant.state(), plant.kinematics()), 0.0, plant.state(), plant.kinematics());
    if (ready_at < 0 && fw.output().telemetry.arm_ready) ready_at = held;
    if (!d.hold) break;
    // THEN no torque while held
    CHECK(d.tau_nm[0] == 0.0);
    CHECK(d.tau_nm[1] == 0.0);
  }
  REQUIRE_FALSE(d.hold);
  CHECK(held > 1900);  // BOOT waits for fresh sensors, arming for two 1 s calibration windows
  CHECK(fw.output().telemetry.mode == twip::Mode::kBalance);
  CHECK(d.mode == "balance");
  // AND the first balancing torque catches the 0.2 rad forward lean (drive forward)
  CHECK(d.tau_nm[0] > 0.0);
  CHECK(d.tau_nm[0] == d.tau_nm[1]);
  // AND every tick went over the bus: frames taken, none dropped or malformed on either side
  CHECK(fw.firmware_counters().ticks == static_cast<uint32_t>(held + 1));
  CHECK(fw.firmware_counters().malformed_frames == 0);
  CHECK(fw.firmware_counters().unknown_frames == 0);
  // AND it was armed by the default timeline's drive frames: none from tick 0 until the
  // status frame (every 10 ticks) said arm_ready, then arm on the next 50 Hz frame (every 20
  // ticks); every frame applied by the operator link
  REQUIRE(ready_at > 0);
  CHECK(held > ready_at);
  CHECK(held <= ready_at + 10 + 20 + 1);
  CHECK(held % 20 == 0);
  CHECK(fw.link_counters().applied == static_cast<uint32_t>(held / 20 + 1));
  CHECK(fw.link_counters().bad_checksum + fw.link_counters().bad_format + fw.link_counters().out_of_range +
            fw.link_counters().repeated_counter + fw.link_counters().skipped_counter ==
        0);
  CHECK(fw.bus_counters().malformed_frames == 0);
  CHECK(fw.bus_counters().unknown_frames == 0);
}

TEST_CASE("a scenario run logs from release: LQR balances 3 s on flat ground from 0.2 rad") {
  Scenario s = parse_scenario(kFlat, "flat.toml");
  int rows = 0;
  double last_tilt = 1.0;
  const RunResult r = run_scenario(s, scenario_controller(s), nullptr, [&](const twip::sim::RunLogRow& row) {
    if (rows == 0) CHECK(row.theta_b_rad == 0.2);  // the first logged tick is the release
    ++rows;
    last_tilt = row.theta_b_rad;
    CHECK(row.mode == "balance");
  });
  CHECK_FALSE(r.fell);
  CHECK(rows == 3000);
  CHECK(r.held_ticks > 0);
  CHECK(std::fabs(last_tilt) < 0.02);
}

TEST_CASE("SIL power-up: with no operator press the firmware never produces torque, standing or falling") {
  // GIVEN the scenario's firmware configuration and plant, the robot free from the first tick
  const Scenario s = parse_scenario(kFlat, "flat.toml");
  const FirmwareInTheLoop::Params p = FirmwareInTheLoop::Params::for_scenario(s, twip::ControllerKind::kLqr);
  twip::ControlLoop loop(p.loop);
  MotorDrivers drivers(p.motors);
  TwipPlant plant(s.plant, s.initial.x_m, s.initial_state());
  SensorSuite sensors(s.sensors, 1);
  twip::Command command = p.command;
  command.request = twip::ModeRequest::kNone;
  bool standby_seen = false;
  // WHEN 3 s run with the button never pressed
  for (int k = 0; k < 3000; ++k) {
    twip::SensorFrame frame = sensors.update(plant.state(), plant.kinematics());
    frame.wheel = drivers.report(frame.wheel);
    const twip::ControlOutput out = loop.step(frame, command);
    standby_seen = standby_seen || out.telemetry.mode == twip::Mode::kStandby;
    // THEN the drivers are never enabled and the plant never gets a torque
    REQUIRE_FALSE(out.actuator.enable);
    REQUIRE(out.actuator.torque_nm[0] == 0.0f);
    REQUIRE(out.actuator.torque_nm[1] == 0.0f);
    plant.step({0.0, 0.0});
  }
  CHECK(standby_seen);
  CHECK(std::fabs(plant.state().theta_b) > 0.5);  // it fell over unpowered: the test ran the falling case too
}
