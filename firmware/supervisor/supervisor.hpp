#pragma once
// The safety and arming state machine (DESIGN.md section 7):
//
//   BOOT --fresh, healthy sensors--> STANDBY (torque off)
//   STANDBY --arm press (a kNone -> kArm edge seen in STANDBY), upright, still and the IMU
//           calibrated--> BALANCE
//   BALANCE --disarm--> disarming: the reference ramps to rest, is held disarm_hold_s,
//                       then STANDBY (torque off: the operator catches the robot)
//   any --e-stop--> FAULT (kEstop)    any --fault cause--> FAULT (latched, torque off)
//   FAULT --reset, every cause gone--> STANDBY, which again needs a new arm press
//   (the ControlLoop's tracking hold stays in BALANCE: at rest, drive ignored, until a disarm)
//
// Requests are levels held by the operator's device; only a press that follows a released
// button (kNone) in STANDBY arms, so neither a held arm nor a disarm/arm glitch re-arms after
// a fault or a disarm. Each tick is two calls: update() before the controller decides the
// mode, gate() after it passes or zeroes the torque. A fault seen in either call zeroes the
// torque of that same tick.

#include <array>
#include <cstdint>

#include "firmware/loop/command.hpp"
#include "hal/types/control_output.hpp"
#include "hal/types/sensor_frame.hpp"

namespace twip {

class Supervisor {
 public:
  struct Params {
    float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, the tick the durations count in
    float boot_fresh_s = 0.01f;      // s of all-fresh, healthy sensors before BOOT -> STANDBY
    float max_stale_s = 0.005f;      // s a sensor may go without a fresh sample; one tick more faults
    uint32_t overrun_fault_ticks = 3;  // consecutive overrun reports that fault (a count of events, one is jitter)
    float balance_entry_rad = 0.25f;   // rad, |theta_b| allowed at arming (the paper releases at 0.2)
    float arm_max_pitch_rate_radps = 0.5f;  // rad/s, |dtheta_b| allowed at arming: the body is still
    float arm_max_speed_mps = 0.2f;    // m/s, |path speed| allowed at arming: the wheels are still
    float tilt_limit_rad = 0.8f;       // rad, |theta_b| beyond which BALANCE faults: the robot is falling
    float disarm_hold_s = 0.5f;        // s, a disarm holds the robot at rest this long before torque off

    // Returns nullptr when the parameters are usable, else the name of the first bad field.
    const char* validate() const;
  };

  // The estimates the state machine looks at, from the tick being run.
  struct Input {
    float theta_b_rad = 0.0f;        // estimated pitch
    float dtheta_b_radps = 0.0f;     // estimated pitch rate
    float speed_mps = 0.0f;          // estimated path speed
    bool reference_at_rest = false;  // the reference's speed was zero at the end of the previous tick
    bool imu_calibrated = false;     // the IMU's standstill calibration holds a passed window
                                     // (ImuCalibration): arming needs it, balancing never ends on it
  };

  Supervisor();
  explicit Supervisor(const Params& params);

  void reset();

  // Advances the state machine by one tick. Returns the mode the tick runs in: torque may
  // only be produced in Mode::kBalance.
  Mode update(const SensorFrame& frame, const Input& in, ModeRequest request);

  // A fault found outside the supervisor (the RunawayMonitor) while balancing: FAULT is
  // latched and gate() zeroes this tick's torque. Ignored outside BALANCE.
  void report_fault(FaultCode code) {
    if (mode_ == Mode::kBalance && code != FaultCode::kNone) latch(code);
  }

  // Passes torque_nm through (enable = true) in BALANCE; zero torque and enable = false in
  // every other mode. demand_nm is the controller's planar torque before allocation (the
  // allocator zeroes a non-finite demand, so it is checked here): a non-finite demand or
  // torque latches FAULT (kNonFiniteOutput) and the tick's torque is zero.
  ActuatorCommand gate(const std::array<float, kWheelCount>& torque_nm, float demand_nm);

  Mode mode() const { return mode_; }
  FaultCode fault() const { return fault_; }  // the latched cause; kNone outside FAULT
  // BALANCE after a disarm: the reference must go to rest (the loop overrides the command).
  bool disarming() const { return disarming_; }
  // STANDBY with the arm button released, the body upright and still and the IMU calibrated:
  // a press arms.
  bool arm_ready() const { return arm_ready_; }
  const Params& params() const { return params_; }
  // The durations in ticks of dt_s, derived once at construction.
  uint32_t boot_fresh_ticks() const { return boot_fresh_ticks_; }
  uint32_t max_stale_ticks() const { return max_stale_ticks_; }

 private:
  void count_ticks(const SensorFrame& frame);
  FaultCode cause(const SensorFrame& frame, float theta_b_rad) const;
  bool all_fresh(const SensorFrame& frame) const;
  bool upright_and_still(const SensorFrame& frame, const Input& in) const;
  void standby(const SensorFrame& frame, const Input& in, ModeRequest request);
  void balance(const Input& in, ModeRequest request);
  void latch(FaultCode code);
  void enter_standby();

  Params params_;
  uint32_t disarm_hold_ticks_ = 0;  // disarm_hold_s in ticks, derived once
  uint32_t boot_fresh_ticks_ = 1;   // boot_fresh_s in ticks (at least 1)
  uint32_t max_stale_ticks_ = 0;    // max_stale_s in ticks
  Mode mode_ = Mode::kBoot;
  FaultCode fault_ = FaultCode::kNone;
  uint32_t healthy_ticks_ = 0;  // consecutive all-fresh, healthy ticks (for BOOT)
  uint32_t imu_stale_ticks_ = 0;
  std::array<uint32_t, kWheelCount> encoder_stale_ticks_{};
  uint32_t overrun_ticks_ = 0;
  bool arm_released_ = false;  // in STANDBY, a kNone request has been seen since the last arm/other request
  bool arm_ready_ = false;
  bool disarming_ = false;
  uint32_t rest_ticks_ = 0;    // disarming: ticks the reference has been at rest
};

}  // namespace twip
