#pragma once
// ControlLoop: one control tick, SensorFrame + Command -> ControlOutput (DESIGN.md section 1).
// Owns the whole chain by value, so its owner allocates it statically:
//   IMU standstill calibration (arming waits for it) -> attitude -> wheel odometry -> heading ->
//   rate differentiators -> supervisor -> slope EKF -> EPE -> wheel slip detector -> wheel
//   disturbance observer ->
//   reference -> controller (LQR | SMC | SMC+EPE | SMC+EPE+, Command::controller) + yaw-rate
//   controller -> torque allocation (balance first) -> runaway monitor -> supervisor gate.
// The runaway monitor's trip latches FAULT; its controlled stop (a tracking trip on a sound
// vertical, runaway_monitor.hpp) instead re-anchors the reference at rest where the robot
// stands and overrides the drive command, like a disarm's ramp but without the torque off,
// until the operator disarms (Telemetry::tracking_hold).
//
//   static twip::ControlLoop loop{twip::ControlLoop::Params{}};  // params.validate() == nullptr
//   const twip::ControlOutput out = loop.step(frame, command);   // every dt_s
//
// Pure in its inputs: no clock, no I/O, no allocation, every member initialised, so two loops
// fed the same frames and commands produce bitwise identical outputs. A sample that is not
// fresh (or not finite) is never fed to the chain: the last valid one is held, and the
// supervisor alone decides when a gap is a fault.

#include <array>

#include "firmware/control/controllers.hpp"
#include "firmware/control/reference_generator.hpp"
#include "firmware/control/torque_allocator.hpp"
#include "firmware/control/wheel_disturbance_observer.hpp"
#include "firmware/control/wheel_slip_detector.hpp"
#include "firmware/control/yaw_rate_controller.hpp"
#include "firmware/estimation/attitude_estimator.hpp"
#include "firmware/estimation/equilibrium_point_estimator.hpp"
#include "firmware/estimation/heading_estimator.hpp"
#include "firmware/estimation/imu_calibration.hpp"
#include "firmware/estimation/rate_differentiator.hpp"
#include "firmware/estimation/slope_ekf.hpp"
#include "firmware/estimation/traction_hold.hpp"
#include "firmware/estimation/wheel_odometry.hpp"
#include "firmware/loop/command.hpp"
#include "firmware/model/robot_params.hpp"
#include "firmware/supervisor/runaway_monitor.hpp"
#include "firmware/supervisor/supervisor.hpp"
#include "hal/types/control_output.hpp"
#include "hal/types/sensor_frame.hpp"

namespace twip {

class ControlLoop {
 public:
  static constexpr float kDefaultDt = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);

  struct Params {
    float dt_s = kDefaultDt;  // s, the fixed tick; every component's dt_s must equal it
    // The one robot every model-based component is built on (passed to it at construction).
    RobotParams robot{};
    // Arming waits for one still, plausible window; its gyro bias seeds the attitude estimator.
    ImuCalibration::Params calibration{};
    AttitudeEstimator::Params attitude{};
    WheelOdometry::Params odometry{};
    HeadingEstimator::Params heading{};
    // Differentiates the pitch and wheel rates for the attitude estimator's acceleration
    // compensation (the axle's path acceleration and the sensor's lever arm); 20 ms keeps
    // rate noise out of the derivative at a lag the 0.2 rad/s attitude crossover never sees.
    RateDifferentiator::Params rate{.dt_s = kDefaultDt, .tau_s = 0.02f};
    SlopeEkf::Params slope{};
    ReferenceGenerator::Params reference{};
    // The ground's torque on the wheel, for lqr-epe (runs while balancing).
    WheelDisturbanceObserver::Params disturbance{};
    // Holds the slope EKF and the disturbance observer while the wheels' yaw rate parts from
    // the gyro's (a wheel lifted off or slipping).
    WheelSlipDetector::Params slip{};
    // While it reports a slip that began past engage_radps the controllers see the wheel rate of
    // the tick before it, and a wheel angle advanced by that rate (a spinning wheel fed back
    // spins further).
    TractionHold::Params traction{};
    Controllers::Params controllers = Controllers::Params::for_robot(RobotParams{});
    YawRateController::Params yaw{};
    TorqueAllocator::Params allocator{};
    Supervisor::Params supervisor{};
    RunawayMonitor::Params runaway{};  // trips FAULT (kRunaway) on a robot that no longer tracks

    // `robot`, every component's tick dt_s, the sliding surfaces designed for the robot
    // (Controllers::Params::for_robot).
    static Params for_robot(const RobotParams& robot, float dt_s = kDefaultDt);
    // nullptr, or "robot" (its bad field: RobotParams::validate), or the component whose
    // params are bad on `robot` ("slope"), or "<component>.dt_s" when its tick differs from
    // dt_s.
    const char* validate() const;
  };

  explicit ControlLoop(const Params& params);
  void reset();
  ControlOutput step(const SensorFrame& frame, const Command& command);

  const Params& params() const { return params_; }
  const SlopeEstimate& slope_estimate() const { return slope_; }
  const ImuCalibrationResult& calibration() const { return calibration_.result(); }
  const RunawayCheck& runaway() const { return runaway_check_; }  // the last balancing tick's

 private:
  void hold_valid_wheels(const SensorFrame& frame);

  Params params_;
  float wheel_radius_m_;  // m, params_.robot.r
  ImuCalibration calibration_;
  AttitudeEstimator attitude_;
  WheelOdometry odometry_;
  HeadingEstimator heading_;
  RateDifferentiator pitch_rate_;
  RateDifferentiator wheel_rate_;
  Supervisor supervisor_;
  RunawayMonitor runaway_;
  SlopeEkf slope_ekf_;
  EquilibriumPointEstimator epe_;
  ReferenceGenerator reference_;
  WheelDisturbanceObserver disturbance_observer_;
  WheelSlipDetector slip_;
  TractionHold traction_;
  Controllers controllers_;
  YawRateController yaw_;
  TorqueAllocator allocator_;

  // State carried from one tick to the next.
  std::array<WheelSample, kWheelCount> held_wheel_{};  // last fresh, finite sample per wheel
  std::array<bool, kWheelCount> wheel_seen_{};         // a valid sample has arrived since reset
  WheelOdometryEstimate wheel_{};
  SlopeEstimate slope_{};
  RunawayCheck runaway_check_{};
  WheelDisturbance disturbance_{};
  float ddtheta_b_radps2_ = 0.0f;  // previous tick's rate derivatives, for the attitude estimator
  float ddtheta_w_radps2_ = 0.0f;
  float tau_applied_nm_ = 0.0f;    // planar torque sent to the motors in the previous tick
  bool saturated_ = false;         // the previous tick's planar torque was clipped or slew limited
  bool planar_clipped_ = false;    // the previous tick's planar torque was clipped at the motors' limit
  bool yaw_clipped_ = false;       // the previous tick's yaw difference was clipped
  bool reference_at_rest_ = false; // the previous tick's reference speed was zero (disarm hold)
};

}  // namespace twip
