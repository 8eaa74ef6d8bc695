#include "firmware/supervisor/supervisor.hpp"

#include <algorithm>
#include <cmath>

#include "firmware/loop/param_checks.hpp"
#include "firmware/loop/ticks.hpp"

namespace twip {

namespace {

uint32_t count_up(uint32_t n) { return n == UINT32_MAX ? n : n + 1u; }

// Only a fresh sample is used downstream, so only a fresh sample can poison the chain.
bool frame_finite(const SensorFrame& f) {
  if (f.imu.fresh) {
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite(f.imu.gyro_radps[i]) || !std::isfinite(f.imu.accel_mps2[i])) return false;
    }
  }
  for (const WheelSample& w : f.wheel) {
    if (w.fresh && !std::isfinite(w.velocity_radps)) return false;
  }
  return true;
}

bool any_driver_fault(const SensorFrame& f) {
  for (const WheelSample& w : f.wheel) {
    if (w.driver_fault) return true;
  }
  return false;
}

}  // namespace

const char* Supervisor::Params::validate() const {
  if (!positive_finite(dt_s)) return "dt_s";
  // At least one tick of fresh sensors; at most a second of silence before a fault.
  if (!(boot_fresh_s >= dt_s) || !(boot_fresh_s <= 10.0f)) return "boot_fresh_s";
  if (!(max_stale_s >= 0.0f) || !(max_stale_s <= 1.0f)) return "max_stale_s";
  if (overrun_fault_ticks < 1u) return "overrun_fault_ticks";
  if (!(tilt_limit_rad > 0.0f) || !(tilt_limit_rad < 1.5707964f)) return "tilt_limit_rad";
  if (!(balance_entry_rad > 0.0f) || !(balance_entry_rad < tilt_limit_rad)) return "balance_entry_rad";
  if (!positive_finite(arm_max_pitch_rate_radps)) return "arm_max_pitch_rate_radps";
  if (!positive_finite(arm_max_speed_mps)) return "arm_max_speed_mps";
  // Zero is allowed (torque off once at rest); an hour bounds the tick count.
  if (!(disarm_hold_s >= 0.0f) || !(disarm_hold_s <= 3600.0f)) return "disarm_hold_s";
  return nullptr;
}

Supervisor::Supervisor() : Supervisor(Params{}) {}

// The durations in ticks of dt_s, once; parameters that fail validation are never run, so
// their durations stay at the defaults below.
Supervisor::Supervisor(const Params& params) : params_(params) {
  if (params.validate() != nullptr) return;
  disarm_hold_ticks_ = ticks_of(params.disarm_hold_s, params.dt_s);
  boot_fresh_ticks_ = std::max<uint32_t>(1u, ticks_of(params.boot_fresh_s, params.dt_s));
  max_stale_ticks_ = ticks_of(params.max_stale_s, params.dt_s);
}

void Supervisor::reset() {
  mode_ = Mode::kBoot;
  fault_ = FaultCode::kNone;
  healthy_ticks_ = 0;
  imu_stale_ticks_ = 0;
  encoder_stale_ticks_ = {};
  overrun_ticks_ = 0;
  arm_released_ = false;
  arm_ready_ = false;
  disarming_ = false;
  rest_ticks_ = 0;
}

void Supervisor::count_ticks(const SensorFrame& frame) {
  imu_stale_ticks_ = frame.imu.fresh ? 0u : count_up(imu_stale_ticks_);
  for (int i = 0; i < kWheelCount; ++i) {
    encoder_stale_ticks_[i] = frame.wheel[i].fresh ? 0u : count_up(encoder_stale_ticks_[i]);
  }
  overrun_ticks_ = frame.overrun ? count_up(overrun_ticks_) : 0u;
}

// The first present fault cause, most fundamental first: a non-finite value makes every
// other check meaningless, a dead driver makes its encoder stale. Tilt is only a fault while
// balancing (a robot parked on its stand may lean); the caller applies that rule.
FaultCode Supervisor::cause(const SensorFrame& frame, float theta_b_rad) const {
  if (!frame_finite(frame) || !std::isfinite(theta_b_rad)) return FaultCode::kNonFiniteInput;
  if (any_driver_fault(frame)) return FaultCode::kMotorDriver;
  if (imu_stale_ticks_ > max_stale_ticks_) return FaultCode::kImuStale;
  for (uint32_t n : encoder_stale_ticks_) {
    if (n > max_stale_ticks_) return FaultCode::kEncoderStale;
  }
  if (overrun_ticks_ >= params_.overrun_fault_ticks) return FaultCode::kOverrun;
  if (std::fabs(theta_b_rad) > params_.tilt_limit_rad) return FaultCode::kTilt;
  return FaultCode::kNone;
}

bool Supervisor::all_fresh(const SensorFrame& frame) const {
  return frame.imu.fresh && frame.wheel[kLeftWheel].fresh && frame.wheel[kRightWheel].fresh;
}

bool Supervisor::upright_and_still(const SensorFrame& frame, const Input& in) const {
  return all_fresh(frame) && in.imu_calibrated && std::fabs(in.theta_b_rad) <= params_.balance_entry_rad &&
         std::fabs(in.dtheta_b_radps) <= params_.arm_max_pitch_rate_radps &&
         std::fabs(in.speed_mps) <= params_.arm_max_speed_mps;
}

void Supervisor::latch(FaultCode code) {
  mode_ = Mode::kFault;
  fault_ = code;
  disarming_ = false;
}

void Supervisor::enter_standby() {
  mode_ = Mode::kStandby;
  fault_ = FaultCode::kNone;
  disarming_ = false;
  arm_released_ = false;  // the request of the entering tick decides, see standby()
}

// A press is consumed whether or not it arms: a refused arm needs a new press, so a button
// held while the robot is lifted upright never arms by itself.
void Supervisor::standby(const SensorFrame& frame, const Input& in, ModeRequest request) {
  if (request == ModeRequest::kArm) {
    const bool press = arm_released_;
    arm_released_ = false;
    if (press && upright_and_still(frame, in)) {
      mode_ = Mode::kBalance;
      rest_ticks_ = 0;
    }
    return;
  }
  arm_released_ = request == ModeRequest::kNone;
}

void Supervisor::balance(const Input& in, ModeRequest request) {
  if (request == ModeRequest::kDisarm && !disarming_) {
    disarming_ = true;
    rest_ticks_ = 0;
  }
  if (!disarming_) return;
  rest_ticks_ = in.reference_at_rest ? count_up(rest_ticks_) : 0u;
  if (rest_ticks_ >= disarm_hold_ticks_) enter_standby();
}

Mode Supervisor::update(const SensorFrame& frame, const Input& in, ModeRequest request) {
  count_ticks(frame);
  FaultCode now = cause(frame, in.theta_b_rad);
  if (now == FaultCode::kTilt && mode_ != Mode::kBalance && mode_ != Mode::kFault) {
    now = FaultCode::kNone;
  }
  const Mode before = mode_;
  if (request == ModeRequest::kEstop && mode_ != Mode::kFault) {
    latch(FaultCode::kEstop);
  } else if (now != FaultCode::kNone && mode_ != Mode::kBoot && mode_ != Mode::kFault) {
    latch(now);
  } else {
    switch (mode_) {
      case Mode::kBoot:
        // Sensors may start late: BOOT waits for them instead of faulting.
        healthy_ticks_ = (now == FaultCode::kNone && all_fresh(frame)) ? count_up(healthy_ticks_) : 0u;
        if (healthy_ticks_ >= boot_fresh_ticks_) enter_standby();
        break;
      case Mode::kStandby:
        standby(frame, in, request);
        break;
      case Mode::kBalance:
        balance(in, request);
        break;
      case Mode::kFault:
        // Reset needs every cause gone (the e-stop released, the tilt included) and fresh
        // sensors to prove it.
        if (request == ModeRequest::kReset && now == FaultCode::kNone && all_fresh(frame)) enter_standby();
        break;
    }
  }
  // The tick that enters STANDBY counts as seen in STANDBY: its request, if released, lets
  // the next tick's press arm.
  if (mode_ == Mode::kStandby && before != Mode::kStandby) arm_released_ = request == ModeRequest::kNone;
  arm_ready_ = mode_ == Mode::kStandby && arm_released_ && upright_and_still(frame, in);
  return mode_;
}

ActuatorCommand Supervisor::gate(const std::array<float, kWheelCount>& torque_nm, float demand_nm) {
  ActuatorCommand out{};
  if (mode_ != Mode::kBalance) return out;
  bool finite = std::isfinite(demand_nm);
  for (float t : torque_nm) finite = finite && std::isfinite(t);
  if (!finite) {
    latch(FaultCode::kNonFiniteOutput);
    return out;
  }
  out.torque_nm = torque_nm;
  out.enable = true;
  return out;
}

}  // namespace twip
