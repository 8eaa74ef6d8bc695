#pragma once
// The IMU samples the loop may use, whichever IMU delivers them: a sample that jumps further
// from the last accepted sample than the body can move in one sample is not used (handed on
// as not fresh, and counted). The supervisor then sees an IMU that went quiet: a short burst
// is bridged like lost frames, a long one faults as kImuStale
// (Supervisor::Params::max_stale_s). After reanchor_samples rejected samples in a row
// the new level becomes the reference, so a robot that has faulted can be reset. A sample
// equal in all six values to the previous one for more than max_identical_samples in a row is
// not used either (stuck_samples): a sensor stuck behind a live interface (CAN, or a BMI088
// whose registers freeze while SPI works), since a real BMI088's noise is several LSB on
// every axis.

#include <cstdint>

#include "hal/types/sensor_frame.hpp"

namespace twip::app {

class ImuPlausibility {
 public:
  struct Params {
    float max_gyro_step_radps = 0.5f;    // rad/s, largest change of the PITCH rate from the last accepted sample: paper-piecewise's x = 9 m valley impacts step it by up to 0.155 per 1 ms tick (seeds 1-8, 0.3 m/s); a 0.6 rad/s pitch-gyro jump below 1.0 ran the robot away unfaulted
    float max_gyro_step_other_radps = 1.0f;  // rad/s, the same for the roll and yaw axes: a wheel dropping off a 3 cm bump (MuJoCo) steps the yaw rate past 0.5
    float max_accel_step_mps2 = 200.0f;  // m/s^2, largest change of a specific force from the last accepted sample: the wheel's impacts in paper-piecewise's x = 9 m valley step it by up to 61 m/s^2 in one sample (30 faulted a balancing robot there); a BMI088 reads +-24 g
    uint32_t reanchor_samples = 10;      // rejected jumps in a row after which the new level is accepted
    uint32_t max_identical_samples = 2;  // repeats of the previous sample still used; the next is stuck

    const char* validate() const;  // nullptr, or the bad field
  };

  explicit ImuPlausibility(const Params& params) : params_(params) {}

  // `sample` as the loop may use it: fresh only if it passed.
  ImuSample check(const ImuSample& sample);

  uint32_t jump_samples() const { return jump_samples_; }    // rejected as a jump
  uint32_t stuck_samples() const { return stuck_samples_; }  // rejected as a repeat of the previous sample

 private:
  bool jumped(const ImuSample& s) const;

  Params params_;
  ImuSample reference_{};  // the last fresh sample accepted
  bool have_reference_ = false;
  uint32_t rejected_in_row_ = 0;
  uint32_t jump_samples_ = 0;
  ImuSample previous_{};        // the last fresh sample received, used or not
  bool have_previous_ = false;
  uint32_t identical_ = 0;      // fresh samples in a row equal to the one before
  uint32_t stuck_samples_ = 0;
};

}  // namespace twip::app
