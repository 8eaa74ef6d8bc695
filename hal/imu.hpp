#pragma once
// The inertial sensor as the app reads it once per tick. The sample is in the ControlLoop's
// own vocabulary (hal/types/sensor_frame.hpp, data only); implementations quantise it to the
// resolution of firmware/loop/sensor_scaling.hpp, so every source quantises the same way.

#include "hal/types/sensor_frame.hpp"

namespace twip::hal {

class Imu {
 public:
  // The latest sample; `fresh` is true only if it arrived since the previous call.
  virtual ImuSample read() = 0;

 protected:
  ~Imu() = default;
};

}  // namespace twip::hal
