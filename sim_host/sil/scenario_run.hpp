#pragma once
// One scenario run in process. Each 1 ms tick reads the plant's sensor models into a
// SensorFrame, asks the controller for the motor torques, logs the tick and steps the plant
// with the torques held. While the controller asks to hold (the firmware booting), the
// plant is held still: not stepped, not logged, its clock stays at 0; the sensors still
// sample it. Stops early when the robot has fallen or has left the checked ground; a
// RunFailureMonitor (run_failure_monitor.hpp) flags runs that ran away.

#include <array>
#include <functional>
#include <string_view>
#include <vector>

#include "hal/types/sensor_frame.hpp"
#include "sim_host/plant/twip_plant.hpp"
#include "sim_host/report/run_log.hpp"
#include "sim_host/scenario/scenario.hpp"
#include "sim_host/sil/run_failure_monitor.hpp"

namespace twip::sim {

// Beyond horizontal the planar model no longer describes a robot: the body is on the ground.
inline constexpr double kFallTiltRad = 1.5707963267948966;
// A controller that has not released the robot after this long holding it never will (the
// firmware's IMU calibration needs 2 s of a still robot before an arm press can land).
inline constexpr double kMaxHold_s = 10.0;

// What a controller decides in one tick and what the log records of it.
struct TickDecision {
  std::array<double, 2> tau_nm{};  // per-motor torque command, forward positive
  double tau_demand_nm = 0.0;      // planar torque the control law asked for (log: tau_cmd_nm)
  double pos_ref_m = 0.0;          // in the plant's path position (p = r theta_w)
  double vel_ref_mps = 0.0;
  double theta_b_ref_rad = 0.0;
  double alpha_hat_rad = 0.0;
  double yaw_rate_ref_radps = 0.0;
  std::string_view mode = kOpenLoopMode;
  bool hold = false;               // keep the robot still this tick (not released yet)
  bool tracking_hold = false;      // the firmware stopped tracking: its runaway monitor's controlled stop
};

// `plant` and `kin` are the truth at the start of the tick: a controller must not look at
// them, but the log adapter may use the state to express references in the plant's
// coordinates, and the oracle-slope diagnostic hands the firmware kin.alpha_rad.
using TickController = std::function<TickDecision(const SensorFrame& frame, double t_s, const PlantState& plant,
                                                  const PlantKinematics& kin)>;

struct RunResult {
  int ticks = 0;              // ticks simulated after release
  int held_ticks = 0;         // ticks the robot was held before release
  bool fell = false;          // |theta_b| reached kFallTiltRad
  RunFailure failure{};       // ran away / left the checked ground (the run ends there)
  double end_time_s = 0.0;    // time of the fall, or the duration
  double end_x_m = 0.0;       // wheel-centre x at the end
  double start_energy_j = 0.0;
  double end_energy_j = 0.0;
  std::vector<ContactEvent> events;
};

// What the firmware reports of one tick, however it travelled (in process: its Telemetry;
// over CAN: the trace frames).
struct FirmwareReport {
  Mode mode = Mode::kBoot;
  float pos_m = 0.0f;           // its own path-position estimate
  float tau_cmd_nm = 0.0f;      // planar torque its control law asked for
  float pos_ref_m = 0.0f;       // reference, in its own path position
  float vel_ref_mps = 0.0f;
  float theta_b_ref_rad = 0.0f;
  float alpha_hat_rad = 0.0f;
  float yaw_rate_ref_radps = 0.0f;
  bool tracking_hold = false;   // its runaway monitor's controlled stop (Telemetry::tracking_hold)
};

// The log's view of a firmware tick (tau_nm is left to the caller): held until the firmware
// has released the robot; the reference starts where the firmware's odometry says the robot
// stands and is expressed in the plant's path position by the offset between the two at
// release, which `offset_m` carries from tick to tick. The in-process loop and the lockstep
// HIL plant both use it, so their logs agree.
TickDecision firmware_decision(const FirmwareReport& report, bool released, double r,
                               const PlantState& plant, double& offset_m);

// The zero-torque "controller" of kind none; it reports the scenario's reference so that
// the log shows what a controller would have been asked to track.
TickController zero_torque_controller(const Scenario& scenario);

// The firmware's FirmwareApp on an in-process bus (firmware_in_the_loop.hpp) as a TickController; kNone gives
// zero_torque_controller. Throws ScenarioError when the firmware rejects the scenario.
TickController scenario_controller(const Scenario& scenario);

// Called with every logged row (may be empty).
using RowSink = std::function<void(const RunLogRow& row)>;

// Throws ScenarioError when the plant rejects the scenario (one line naming the file), or
// the controller holds the robot for more than kMaxHold_s. `log` may be null.
RunResult run_scenario(const Scenario& scenario, const TickController& controller, RunLog* log,
                       const RowSink& sink = {});

}  // namespace twip::sim
