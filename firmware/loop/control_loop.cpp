#include "firmware/loop/control_loop.hpp"

#include <cmath>

#include "firmware/loop/param_checks.hpp"

namespace twip {
namespace {

// A disarm brings the robot to rest where it is, whatever the operator's reference was.
Command rest_command(const Command& command) {
  Command c = command;
  c.reference = ReferenceMode::kVelocity;
  c.target_speed_mps = 0.0f;
  c.target_yaw_rate_radps = 0.0f;
  return c;
}

}  // namespace

ControlLoop::Params ControlLoop::Params::for_robot(const RobotParams& robot, float dt_s) {
  Params p;
  p.dt_s = dt_s;
  p.robot = robot;
  p.calibration.dt_s = dt_s;
  p.attitude.dt_s = dt_s;
  p.odometry.dt_s = dt_s;
  p.heading.dt_s = dt_s;
  p.rate.dt_s = dt_s;
  p.slope.dt_s = dt_s;
  p.reference.dt_s = dt_s;
  p.disturbance.dt_s = dt_s;
  p.slip.dt_s = dt_s;
  p.traction.dt_s = dt_s;
  p.controllers = Controllers::Params::for_robot(robot);
  p.controllers.lqr_epe.set_dt_s(dt_s);
  p.yaw.dt_s = dt_s;
  p.allocator.dt_s = dt_s;
  p.supervisor.dt_s = dt_s;
  p.runaway.dt_s = dt_s;
  return p;
}

const char* ControlLoop::Params::validate() const {
  if (!positive_finite(dt_s)) return "dt_s";
  if (robot.validate() != nullptr) return "robot";
  if (calibration.validate() != nullptr) return "calibration";
  if (calibration.dt_s != dt_s) return "calibration.dt_s";
  if (attitude.validate() != nullptr) return "attitude";
  if (attitude.dt_s != dt_s) return "attitude.dt_s";
  if (odometry.validate() != nullptr) return "odometry";
  if (odometry.dt_s != dt_s) return "odometry.dt_s";
  if (heading.validate(robot) != nullptr) return "heading";
  if (heading.dt_s != dt_s) return "heading.dt_s";
  if (rate.validate() != nullptr) return "rate";
  if (rate.dt_s != dt_s) return "rate.dt_s";
  if (slope.validate(robot) != nullptr) return "slope";
  if (slope.dt_s != dt_s) return "slope.dt_s";
  if (reference.validate() != nullptr) return "reference";
  if (reference.dt_s != dt_s) return "reference.dt_s";
  if (disturbance.validate(robot) != nullptr) return "disturbance";
  if (disturbance.dt_s != dt_s) return "disturbance.dt_s";
  if (slip.validate() != nullptr) return "slip";
  if (slip.dt_s != dt_s) return "slip.dt_s";
  if (traction.validate() != nullptr) return "traction";
  if (traction.dt_s != dt_s) return "traction.dt_s";
  if (controllers.validate(robot) != nullptr) return "controllers";
  if (controllers.lqr_epe.trim.dt_s != dt_s) return "controllers.lqr_epe.trim.dt_s";
  if (yaw.validate(robot) != nullptr) return "yaw";
  if (yaw.dt_s != dt_s) return "yaw.dt_s";
  if (allocator.validate() != nullptr) return "allocator";
  if (allocator.dt_s != dt_s) return "allocator.dt_s";
  if (supervisor.validate() != nullptr) return "supervisor";
  if (supervisor.dt_s != dt_s) return "supervisor.dt_s";
  if (runaway.validate() != nullptr) return "runaway";
  if (runaway.dt_s != dt_s) return "runaway.dt_s";
  return nullptr;
}

ControlLoop::ControlLoop(const Params& params)
    : params_(params),
      wheel_radius_m_(params.robot.r),
      calibration_(params.calibration, params.robot.g),
      attitude_(params.attitude, params.robot.g),
      odometry_(params.odometry),
      heading_(params.robot, params.heading),
      pitch_rate_(params.rate),
      wheel_rate_(params.rate),
      supervisor_(params.supervisor),
      runaway_(params.runaway),
      slope_ekf_(params.robot, params.slope),
      epe_(params.robot),
      reference_(params.reference),
      disturbance_observer_(params.robot, params.disturbance),
      slip_(params.slip),
      traction_(params.traction),
      controllers_(params.robot, params.controllers),
      yaw_(params.robot, params.yaw),
      allocator_(params.allocator) {
  reset();
}

void ControlLoop::reset() {
  calibration_.reset();
  attitude_.reset();
  odometry_.reset();
  heading_.reset();
  pitch_rate_.reset();
  wheel_rate_.reset();
  supervisor_.reset();
  runaway_.reset();
  slope_ekf_.reset();
  epe_.reset();
  reference_.reset(0.0f);
  slip_.reset();
  traction_.reset();
  controllers_.reset();
  yaw_.reset();
  allocator_.reset();
  held_wheel_ = {};
  wheel_seen_ = {};
  wheel_ = WheelOdometryEstimate{};
  slope_ = SlopeEstimate{};
  runaway_check_ = RunawayCheck{};
  disturbance_ = WheelDisturbance{};
  ddtheta_b_radps2_ = 0.0f;
  ddtheta_w_radps2_ = 0.0f;
  tau_applied_nm_ = 0.0f;
  saturated_ = false;
  planar_clipped_ = false;
  yaw_clipped_ = false;
  reference_at_rest_ = false;
}

void ControlLoop::hold_valid_wheels(const SensorFrame& frame) {
  for (int i = 0; i < kWheelCount; ++i) {
    const WheelSample& w = frame.wheel[i];
    if (w.fresh && std::isfinite(w.velocity_radps)) {
      held_wheel_[i] = w;
      wheel_seen_[i] = true;
    }
  }
}

ControlOutput ControlLoop::step(const SensorFrame& frame, const Command& command) {
  const Mode before = supervisor_.mode();

  // The first passed standstill window's gyro bias replaces the attitude estimator's and the
  // heading estimator's before this tick's sample is integrated.
  const ImuCalibrationResult& cal = calibration_.update(frame.imu, before != Mode::kBalance);
  if (cal.window_done && cal.passed_windows == 1u) {
    attitude_.set_gyro_bias(cal.gyro_bias_radps);
    heading_.set_gyro_bias(cal.gyro_bias_radps);
  }

  // Estimation. The accelerations and the path speed come from the previous tick: the
  // attitude estimator runs first because every other estimate needs this tick's pitch.
  AttitudeEstimator::Input att_in;
  att_in.imu = frame.imu;
  att_in.motors_off = before != Mode::kBalance;
  att_in.path_accel_mps2 = wheel_radius_m_ * ddtheta_w_radps2_;
  att_in.pitch_accel_radps2 = ddtheta_b_radps2_;
  att_in.slope_rad = slope_.alpha_rad;
  att_in.path_speed_mps = wheel_radius_m_ * wheel_.dtheta_w_radps;
  const AttitudeEstimate att = attitude_.update(att_in);

  hold_valid_wheels(frame);
  // Until both encoders have spoken the odometry would take a zero count as its origin.
  if (wheel_seen_[kLeftWheel] && wheel_seen_[kRightWheel]) {
    wheel_ = odometry_.update(held_wheel_, att.theta_b_rad, att.dtheta_b_radps);
  }
  HeadingEstimator::Input head_in;
  head_in.gyro_radps = frame.imu.gyro_radps;
  head_in.theta_b_rad = att.theta_b_rad;
  head_in.wheel_dphi_radps = {held_wheel_[kLeftWheel].velocity_radps,
                              held_wheel_[kRightWheel].velocity_radps};
  head_in.imu_valid = frame.imu.fresh;
  head_in.wheels_valid = wheel_seen_[kLeftWheel] && wheel_seen_[kRightWheel];
  const HeadingEstimate head = heading_.update(head_in);
  ddtheta_b_radps2_ = pitch_rate_.update(att.dtheta_b_radps).derivative;
  ddtheta_w_radps2_ = wheel_rate_.update(wheel_.dtheta_w_radps).derivative;

  Supervisor::Input sup_in;
  sup_in.theta_b_rad = att.theta_b_rad;
  sup_in.dtheta_b_radps = att.dtheta_b_radps;
  sup_in.speed_mps = wheel_radius_m_ * wheel_.dtheta_w_radps;
  sup_in.reference_at_rest = reference_at_rest_;
  sup_in.imu_calibrated = cal.armable;
  const Mode mode = supervisor_.update(frame, sup_in, command.request);
  const bool balancing = mode == Mode::kBalance;
  if (balancing && before != Mode::kBalance) {
    // A run starts where the robot stands: no position step for the controller.
    reference_.reset(wheel_radius_m_ * wheel_.theta_w_rad);
    runaway_.reset();
    runaway_check_ = RunawayCheck{};
    slip_.reset();
    traction_.reset();
    controllers_.reset();
    yaw_.reset();
    allocator_.reset();
  }

  // The wheels' yaw rate parting from the gyro's means a wheel lifted off or slips: the wheel
  // equation (the loaded wheels') does not hold, and the EKF and the wheel disturbance
  // observer below are held.
  const bool rates_valid = head_in.imu_valid && head_in.wheels_valid;
  const float yaw_mismatch_radps = rates_valid ? head.wheel_yaw_rate_radps - head.yaw_rate_radps : 0.0f;
  const bool slipping = slip_.update(yaw_mismatch_radps, rates_valid);
  // The wheel motion the controllers track: held at the ground speed of the tick before a slip.
  const TractionHold::Wheel ground =
      traction_.update(wheel_.theta_w_rad, wheel_.dtheta_w_radps, balancing && slipping, yaw_mismatch_radps);
  const float pos_m = wheel_radius_m_ * ground.theta_w_rad;

  // The EKF sees the torque that acted over the tick just ended; it freezes itself while
  // not balancing or clipped at the motors' limit, and is told a slip as a clipped window
  // (smc-epe's alpha_hat ran to 19 deg rms on the 3 cm bump before). A slew-limited torque is
  // exactly the one sent and applied, so it is no reason to discard a window: SMC's
  // chattering meets the slew limit on 11-16 % of ticks on paper-sine, which froze the
  // estimate for seconds.
  SlopeEkf::Input ekf_in;
  ekf_in.theta_b_rad = att.theta_b_rad;
  ekf_in.dtheta_b_radps = att.dtheta_b_radps;
  ekf_in.dtheta_w_radps = wheel_.dtheta_w_radps;
  ekf_in.tau_applied_nm = tau_applied_nm_;
  ekf_in.balancing = balancing;
  ekf_in.saturated = planar_clipped_ || slipping;
  slope_ = slope_ekf_.update(ekf_in);
  if (command.slope_override) slope_.alpha_rad = command.slope_override_rad;  // Command: sim only
  const EquilibriumPoint eq = epe_.update(slope_.alpha_rad);

  // Like the EKF, the observer sees the torque of the tick just ended; it starts afresh at
  // each release (a held robot's support force is no ground torque). It is held while the
  // wheels slip: a wheel off the ground is no ground torque either.
  const WheelDisturbanceObserver::Input dob_in{att.theta_b_rad, att.dtheta_b_radps, wheel_.dtheta_w_radps,
                                               tau_applied_nm_, slipping};
  if (balancing && before != Mode::kBalance) disturbance_observer_.reset(dob_in);
  if (balancing) disturbance_ = disturbance_observer_.update(dob_in);

  Reference ref{pos_m, 0.0f, 0.0f, false};
  ControllerOutput ctl{};
  TorqueAllocation alloc{};
  if (balancing) {
    // A disarm, and the runaway monitor's controlled stop, bring the robot to rest.
    const bool to_rest = supervisor_.disarming() || runaway_check_.holding();
    ref = reference_.update(to_rest ? rest_command(command) : command);
    ControllerInput in;
    in.theta_b_rad = att.theta_b_rad;
    in.dtheta_b_radps = att.dtheta_b_radps;
    in.theta_w_rad = ground.theta_w_rad;
    in.dtheta_w_radps = ground.dtheta_w_radps;
    in.pos_ref_m = ref.pos_m;
    in.vel_ref_mps = ref.vel_mps;
    in.acc_ref_mps2 = ref.acc_mps2;
    // The EKF moves in 20 ms steps: its derivative would be impulses, so the rate is 0.
    in.theta_b_eq_rad = eq.theta_b_rad;
    in.theta_b_eq_rate_radps = 0.0f;
    in.alpha_hat_rad = slope_.alpha_rad;
    in.saturated = saturated_;
    in.wheel_disturbance_nm = disturbance_.torque_nm;
    in.wheel_yaw_mismatch_radps = yaw_mismatch_radps;
    ctl = controllers_.update(command.controller, in);
    const YawCommand turn = yaw_.update(YawRateController::Input{
        ref.yaw_rate_radps, ref.yaw_accel_radps2, head.yaw_rate_radps, att.theta_b_rad, yaw_clipped_});
    alloc = allocator_.update(ctl.tau_nm, turn.diff_torque_nm);
    runaway_check_ = runaway_.update({wheel_radius_m_ * wheel_.dtheta_w_radps, ref.vel_mps, pos_m - ref.pos_m,
                                      att.theta_b_rad, att.accel_theta_rad, att.valid});
    if (runaway_check_.tripped()) supervisor_.report_fault(FaultCode::kRunaway);
    // The robot cannot follow on a sound vertical: it stops where it stands (from the next tick).
    if (runaway_check_.hold_began) reference_.reset(pos_m);
  }

  // At rest means neither driving nor turning.
  reference_at_rest_ = balancing && ref.vel_mps == 0.0f && ref.yaw_rate_radps == 0.0f;

  ControlOutput out;
  out.actuator = supervisor_.gate(alloc.torque_nm, ctl.tau_nm);
  if (out.actuator.enable) {
    tau_applied_nm_ = out.actuator.torque_nm[kLeftWheel] + out.actuator.torque_nm[kRightWheel];
    saturated_ = alloc.planar_saturated();
    planar_clipped_ = alloc.tau_clipped || alloc.nonfinite_input;
    yaw_clipped_ = alloc.yaw_clipped;
  } else {
    // Torque is off: the next run ramps up from zero.
    allocator_.reset();
    tau_applied_nm_ = 0.0f;
    saturated_ = false;
    planar_clipped_ = false;
    yaw_clipped_ = false;
  }

  Telemetry& t = out.telemetry;
  t.mode = supervisor_.mode();
  t.fault = supervisor_.fault();
  t.theta_b_rad = att.theta_b_rad;
  t.dtheta_b_radps = att.dtheta_b_radps;
  t.theta_w_rad = wheel_.theta_w_rad;
  t.dtheta_w_radps = wheel_.dtheta_w_radps;
  t.pos_m = pos_m;
  t.pos_ref_m = ref.pos_m;
  t.vel_mps = wheel_radius_m_ * wheel_.dtheta_w_radps;
  t.vel_ref_mps = ref.vel_mps;
  t.theta_b_ref_rad = ctl.theta_b_ref_rad;
  t.alpha_hat_rad = slope_.alpha_rad;
  t.tau_cmd_nm = out.actuator.enable ? ctl.tau_nm : 0.0f;
  t.saturated = out.actuator.enable && alloc.saturated();
  t.heading_rad = head.heading_rad;
  t.yaw_rate_radps = head.yaw_rate_radps;
  t.yaw_rate_ref_radps = ref.yaw_rate_radps;
  t.disarming = supervisor_.disarming();
  t.tracking_hold = supervisor_.mode() == Mode::kBalance && runaway_check_.holding();
  t.arm_ready = supervisor_.arm_ready();
  return out;
}

}  // namespace twip
