#pragma once
// The firmware in the loop: the same ControlLoop::step the robot runs, fed in process with
// the plant's sensor frames through the motor drivers' bus conversions (motor_drivers.hpp),
// and its torques handed back through them. Nothing on the firmware side knows it is
// simulated; the only simulation-side knowledge here is the boot protocol of a test stand:
//
//   BOOT -> STANDBY (the supervisor has seen fresh sensors) -> the operator presses arm
//   (TestStandArm, a request edge) -> BALANCE: released. Until then the robot is held still (the caller does not step the
//   plant), exactly as tests/closed_loop does and as a lockstep twip-plant must.
//
// Scenario -> firmware configuration is in one place, Params::for_scenario: the robot the
// firmware models, the per-motor torque limit of its allocator (the scenario's motor limit,
// the same number the plant saturates at), and the odometry's counts per wheel turn, which
// is taken from the protocol MotorParams so that encoder model, driver and odometry cannot
// disagree on the resolution.

#include <array>

#include "firmware/loop/command.hpp"
#include "firmware/loop/control_loop.hpp"
#include "sim_host/scenario/scenario.hpp"
#include "sim_host/sil/motor_drivers.hpp"
#include "sim_host/sil/test_stand_arm.hpp"

namespace twip::sim {

class FirmwareInTheLoop {
 public:
  struct Params {
    ControlLoop::Params loop = ControlLoop::Params::for_robot(RobotParams{});
    MotorDrivers::Params motors{};
    Command command{};  // controller and reference; `request` is driven by the boot protocol

    // Throws ScenarioError when the scenario's sensors count a turn in a way the motor
    // drivers cannot (e.g. a resolution beyond int32).
    static Params for_scenario(const Scenario& scenario, ControllerKind kind);
    // nullptr, or "loop.<component>" / "motors" naming what is bad.
    const char* validate() const;
  };

  struct Tick {
    ControlOutput out;                         // the loop's output, telemetry included
    std::array<double, kWheelCount> plant_torque_nm{};  // per-motor wheel torque for the plant
    bool released = false;                     // the loop balances: the plant may move
  };

  explicit FirmwareInTheLoop(const Params& params);

  // One control tick on the frame the plant's sensor models delivered.
  Tick step(const SensorFrame& plant_frame);

  const Params& params() const { return params_; }

 private:
  Params params_;
  MotorDrivers drivers_;
  ControlLoop loop_;
  Command command_;      // params.command with the test stand's request
  TestStandArm arm_;     // the test stand's operator
};

// The firmware's ControllerKind for a scenario's controller choice (false for kNone).
bool firmware_kind(ControllerChoice choice, ControllerKind& kind);

}  // namespace twip::sim
