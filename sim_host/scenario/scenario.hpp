#pragma once
// A scenario as a plain value: everything a run needs, read from a TOML file
// (DESIGN.md section 5) by load_scenario().

#include <cstdint>
#include <optional>
#include <string>

#include "sim_host/bus/bus_faults.hpp"
#include "sim_host/plant/plant_config.hpp"
#include "sim_host/plant/plant_state.hpp"
#include "sim_host/plant/sensors/sensor_suite.hpp"
#include "sim_host/scenario/controller_choice.hpp"
#include "sim_host/scenario/operator_timeline.hpp"
#include "sim_host/scenario/robot_file.hpp"

namespace twip::sim {

struct InitialCondition {
  double x_m = 0.0;             // x of the wheel-ground contact point at t = 0
  double theta_b_rad = 0.0;     // body pitch at release
  double dtheta_b_radps = 0.0;  // body pitch rate at release
  double speed_mps = 0.0;       // path speed at release, r * dtheta_w
};

struct ReferenceSpec {
  double speed_mps = 0.0;               // constant path speed (or the speed limit of a move)
  std::optional<double> position_m;     // when set: drive to this path position and hold
  double yaw_rate_radps = 0.0;          // yaw-rate target, left (CCW) positive
  double yaw_rate_from_s = 0.0;         // the yaw-rate target applies from this time on (0 before)

  // The yaw-rate target at time t after the release.
  double yaw_rate_at(double t_s) const { return t_s >= yaw_rate_from_s ? yaw_rate_radps : 0.0; }
};

struct RunSpec {
  double duration_s = 0.0;  // simulated time
  uint64_t seed = 0;        // seeds every sensor's noise
};

struct Scenario {
  std::string name;  // the file's stem, e.g. "paper-sine"
  std::string path;  // the file as given
  // plant.robot is the world's robot ([plant_robot], defaulting to [robot]); firmware_robot
  // is the robot the firmware is told about ([robot] alone). Equal unless the file mismatches them.
  PlantConfig plant{};
  PlantRobotParams firmware_robot{};
  // [robot] file = "PATH" (relative to the scenario's folder): the firmware's configuration
  // and the robot's defaults; the other [robot] keys, [motor] torque_limit and
  // sensors.counts_per_rev override it. Without one: the compiled-in defaults (robots/wip-bot.toml).
  RobotFile robot_file{};
  InitialCondition initial{};
  ReferenceSpec reference{};
  ControllerChoice controller = kNoController;
  // [controller] oracle_slope / --oracle-slope: the firmware is handed the true slope under
  // the wheel instead of its EKF estimate (a diagnostic; Command::slope_override).
  bool oracle_slope = false;
  RunSpec run{};
  SensorSuite::Params sensors{};
  OperatorTimeline commands = OperatorTimeline::arm_at_start();  // [[command]] entries
  bool commands_given = false;  // the file has [[command]]: the operator drives (kRemote)
  FaultSchedule faults;         // [[fault]] entries, injected by the plant's bus node

  // theta_w starts at 0, so the path position p = r theta_w starts at 0.
  PlantState initial_state() const;
};

}  // namespace twip::sim
