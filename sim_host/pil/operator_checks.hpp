#pragma once
// What the PIL run's recorded frames say about the operator's commands over SLCAN: no torque
// before the arm press, and zero torque plus idle drivers on the tick of the e-stop.

#include <cstddef>
#include <vector>

#include "sim_host/pil/frame_recorder.hpp"

namespace twip::sim {

struct OperatorChecks {
  size_t torques_before_arm = 0;   // Set_Input_Torque frames the firmware sent before the first arm frame
  size_t nonzero_before_arm = 0;   // ... of which not zero
  bool arm_sent = false;
  bool estop_sent = false;
  size_t nonzero_after_estop = 0;  // torque frames after the e-stop frame that are not zero
  bool estop_next_tick_zero = false;  // the first two torque frames after the e-stop are zero
  bool idled_after_estop = false;  // both axes were commanded to IDLE after the e-stop
};

OperatorChecks check_operator(const std::vector<RecordedFrame>& record);

}  // namespace twip::sim
