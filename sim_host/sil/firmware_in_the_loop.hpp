#pragma once
// The firmware in the loop, in process: the same FirmwareApp tick twip-fw and the board run,
// on one end of an in-process CAN bus (sim_host/bus/in_process_bus.hpp), and on the other
// end the same PlantBusNode and BusController twip-plant runs in lockstep. Sensor values,
// torques and the firmware's trace all travel as the CAN frames a lockstep HIL run sends,
// so the in-process log is the lockstep log by construction. Each step() is one lockstep
// tick: the plant's frames and SYNC(k), the firmware's tick inside the plant's wait for its
// two torques, the trace read back.
//
// Nothing on either side knows it is in process. The operator is the scenario's [[command]]
// timeline, played as drive frames by the BusController (TimelinePlayer); the default
// timeline presses arm at once. Until the firmware reports BALANCE the robot is held still
// (the caller does not step the plant).
//
// Scenario -> firmware configuration is in one place, Params::for_scenario: the robot the
// firmware models (Scenario::firmware_robot: [robot]; the plant's may differ: [plant_robot]),
// the LQR gains for that robot (the compiled-in set when it is lqr_gains::kRobot, else a CARE
// design at start-up: lqr::balance_gain_for) and the sliding surfaces designed for it
// (Smc::Params::for_robot), all checked against it with a ScenarioError naming the field and
// the limit when one cannot work,
// the per-motor torque limit of its allocator (the scenario's motor limit,
// the same number the plant saturates at), and the odometry's counts per wheel turn, which
// is taken from the protocol MotorParams so that encoder model, driver and odometry cannot
// disagree on the resolution. Params::app() is the FirmwareApp configuration twip-fw uses.

#include <cstdint>

#include "firmware/app/firmware_app.hpp"
#include "firmware/config/firmware_config.hpp"
#include "firmware/loop/command.hpp"
#include "firmware/loop/control_loop.hpp"
#include "sim_host/bus/bus_controller.hpp"
#include "sim_host/bus/in_process_bus.hpp"
#include "sim_host/bus/plant_bus_node.hpp"
#include "sim_host/scenario/scenario.hpp"
#include "sim_host/sil/motor_drivers.hpp"
#include "sim_host/sil/scenario_run.hpp"

namespace twip::sim {

class FirmwareInTheLoop {
 public:
  struct Params {
    // What the rest is derived from (config::firmware_app_params): the scenario's robot file
    // with its [robot], motor limit and encoder overrides, gains derived where not given.
    config::FirmwareConfig config{};
    ControlLoop::Params loop = ControlLoop::Params::for_robot(RobotParams{});
    MotorDrivers::Params motors{};
    // Controller and reference. kRemote (follow the operator's speed and yaw rate) when the
    // scenario has a [[command]] timeline, else its [reference]; the request always comes
    // from the operator's drive frames.
    Command command{};

    // Throws ScenarioError when the scenario's sensors count a turn in a way the motor
    // drivers cannot (e.g. a resolution beyond int32), or a controller cannot run on the
    // firmware's robot (the field and the limit it crosses).
    static Params for_scenario(const Scenario& scenario, ControllerKind kind);
    // nullptr, or "loop.<component>" / "motors" naming what is bad.
    const char* validate() const;
    // The FirmwareApp around `loop`, `motors` and `command` at `rate_hz` (the driver timeout
    // and telemetry period of `config` on that tick), trace frames on (the lockstep log is
    // read from them).
    app::FirmwareAppParams app(uint32_t rate_hz) const;
  };

  // The emulated drivers are the scenario's (plant_node_params). Throws
  // std::invalid_argument when the firmware or the drivers reject their parameters.
  FirmwareInTheLoop(const Scenario& scenario, const Params& params);
  FirmwareInTheLoop(const FirmwareInTheLoop&) = delete;
  FirmwareInTheLoop& operator=(const FirmwareInTheLoop&) = delete;

  // One control tick on the frame the plant's sensor models delivered (a TickController).
  // Before it the firmware's configured command takes the scenario's yaw-rate target at
  // `t_s` (ReferenceSpec::yaw_rate_at) and, with the oracle-slope diagnostic
  // (Scenario::oracle_slope), the true slope under the wheel, kin.alpha_rad, in place of
  // the firmware's estimate.
  TickDecision step(const SensorFrame& plant_frame, double t_s, const PlantState& plant, const PlantKinematics& kin);

  const ControlOutput& output() const { return out_; }  // the firmware's last tick
  const PlantBusCounters& bus_counters() const { return node_.counters(); }
  const PlantBusNode& node() const { return node_; }  // the plant's side of the bus (drivers, faults)
  const app::FirmwareAppCounters& firmware_counters() const { return app_.counters(); }
  const app::FirmwareApp& app() const { return app_; }
  const app::OperatorLinkCounters& link_counters() const { return app_.link().counters(); }
  const Params& params() const { return params_; }

 private:
  // The firmware's side: every tick whose SYNC is queued, until its queue is empty.
  void run_firmware();

  Params params_;
  ReferenceSpec reference_;
  bool oracle_slope_;
  InProcessBus bus_;
  app::FirmwareApp app_;
  PlantBusNode node_;
  BusRunOptions options_{};      // lockstep, no faults
  BusController controller_;
  ControlOutput out_{};
  bool stopped_ = false;
};

// The firmware's configuration for a scenario: its robot file (or the compiled-in defaults)
// with the scenario's [robot], motor torque limit and encoder resolution, the gains the file
// does not give derived for that robot. ScenarioError naming the field and the limit when the
// firmware cannot run it.
config::FirmwareConfig firmware_config(const Scenario& scenario);

}  // namespace twip::sim
