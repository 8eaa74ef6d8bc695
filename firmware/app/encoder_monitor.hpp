#pragma once
// Each wheel's count checked against its driver's velocity: between two fresh samples the
// count must move by the velocity times the time between them, within max_step_error_rad.
// A count that does not (an encoder jump, or the position restarting from 0 after the
// driver rebooted) marks that wheel's sample driver_fault on that tick, which the
// supervisor latches as FAULT kMotorDriver on the same tick. The difference is taken
// modulo 2^32, so a count wrapping past the int32 limit is continuous (wheel_odometry does
// the same).

#include <array>
#include <cstdint>

#include "firmware/estimation/wheel_odometry.hpp"
#include "hal/types/sensor_frame.hpp"

namespace twip::app {

class EncoderMonitor {
 public:
  struct Params {
    float max_step_error_rad = 0.05f;  // rad of wheel angle a count may differ from velocity x time
    float dt_s = 0.001f;               // s, the tick (FirmwareAppParams: the loop's dt_s)
    int32_t counts_per_rev = WheelOdometry::Params{}.counts_per_rev;  // wheel counts per revolution (the loop's odometry)

    const char* validate() const;  // nullptr, or the bad field
  };

  explicit EncoderMonitor(const Params& params);

  // Flags driver_fault on a wheel whose fresh count jumped.
  void check(std::array<WheelSample, kWheelCount>& wheels);

  // Ticks that did not run (lockstep: SYNC numbers skipped): the wheels moved meanwhile.
  void skip_ticks(uint32_t ticks);

  uint32_t jumps() const { return jumps_; }

 private:
  Params params_;
  float max_error_counts_;
  std::array<int32_t, kWheelCount> last_count_{};
  std::array<float, kWheelCount> last_velocity_{};
  std::array<uint32_t, kWheelCount> ticks_since_{};
  std::array<bool, kWheelCount> have_{};
  uint32_t jumps_ = 0;
};

}  // namespace twip::app
