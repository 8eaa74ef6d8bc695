#pragma once
// Where the app sends each tick's telemetry (CAN frames, a log file, a console).

#include <cstdint>

#include "hal/loop_timing.hpp"
#include "hal/types/control_output.hpp"

namespace twip::hal {

class TelemetrySink {
 public:
  // One call per tick; must not block the loop (drop rather than wait).
  virtual void publish(uint32_t tick, const ControlOutput& output, const LoopTiming& timing) = 0;

 protected:
  ~TelemetrySink() = default;
};

}  // namespace twip::hal
