// QEMU smoke image (netduinoplus2, STM32F405: same core and FPU as the board, no CAN).
// Boots through the board's startup code, runs the firmware's ControlLoop for 4000 ticks
// (2 s calibrating, then balancing) per kind of the controller table (controller_kinds.hpp)
// on a synthetic sensor stream (robot at rest, leaning 0.05 rad forward), prints the first
// balancing tick, the last tick and the instruction cost of step() on the balancing ticks
// (median and max; the calibrating ticks run no controller) over semihosting, and
// exits with status 0 only if every torque was finite and the lean was first answered by
// forward torque (the sign convention of DESIGN.md section 3). Later ticks are not judged:
// with no plant the lean never changes, and the estimators (EPE, slope EKF) come to take it
// for the equilibrium.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "firmware/loop/sensor_scaling.hpp"
#include "platform/qemu-netduinoplus2/cycle_counter.hpp"
#include "platform/qemu-netduinoplus2/semihosting.hpp"
#include "platform/stm32f4/firmware_core.hpp"
#include "platform/stm32f4/text_line.hpp"

using namespace twip;
using twip::stm32f4::TextLine;

namespace {

constexpr int kTicks = 4000;  // 2 s of IMU standstill calibration, then about 2 s balancing
constexpr float kLeanRad = 0.05f;

// What the sensors of a robot standing still at pitch theta deliver, quantised like the
// BMI088 driver: specific force (-g sin theta, 0, g cos theta) in the body frame.
SensorFrame leaning_frame(float theta) {
  SensorFrame f;
  const auto accel = [](float mps2) {
    return accel_from_raw(static_cast<int16_t>(std::lround(mps2 / kAccelLsbMps2)));
  };
  f.imu.accel_mps2 = {accel(-9.80665f * std::sin(theta)), 0.0f, accel(9.80665f * std::cos(theta))};
  f.imu.fresh = true;
  for (auto& w : f.wheel) w.fresh = true;
  return f;
}

}  // namespace

extern "C" void HardFault_Handler() {
  qemu::semihost_write("qemu smoke: HardFault\n");
  qemu::semihost_exit(3);
}

int main() {
  static stm32f4::FirmwareCore core;
  static std::array<uint32_t, kTicks> cost{};
  qemu::CycleCounter counter(stm32f4::systick_regs());
  const SensorFrame frame = leaning_frame(kLeanRad);
  bool ok = true;

  for (const ControllerKindRow& run : kControllerKinds) {
    core.reset();
    Command command;
    command.controller = run.kind;
    ControlOutput out;
    bool finite = true;
    float first_tau = 0.0f;  // planar torque of the first tick with the drivers enabled
    bool enabled = false;
    size_t balancing = 0;  // ticks costed: those that ran in BALANCE
    for (int i = 0; i < kTicks; ++i) {
      // The operator presses arm once the loop says a press arms (STANDBY, IMU calibrated).
      command.request = out.telemetry.arm_ready ? ModeRequest::kArm : ModeRequest::kNone;
      const uint32_t start = counter.now();
      out = core.step(frame, command);
      const uint32_t spent = counter.since(start);
      if (out.telemetry.mode == Mode::kBalance) cost[balancing++] = spent;
      finite = finite && std::isfinite(out.actuator.torque_nm[0]) && std::isfinite(out.actuator.torque_nm[1]);
      if (out.actuator.enable && !enabled) first_tau = out.telemetry.tau_cmd_nm;
      enabled = enabled || out.actuator.enable;
    }
    std::sort(cost.begin(), cost.begin() + static_cast<std::ptrdiff_t>(balancing));
    const uint32_t median = balancing > 0 ? qemu::CycleCounter::instructions(cost[balancing / 2]) : 0u;
    const uint32_t worst = balancing > 0 ? qemu::CycleCounter::instructions(cost[balancing - 1]) : 0u;
    const bool forward = enabled && first_tau > 0.0f && balancing > 0;
    ok = ok && finite && forward;
    qemu::semihost_write(TextLine{}
                             .text(run.name)
                             .text(": mode ").u32(static_cast<uint32_t>(out.telemetry.mode))
                             .text(" pitch_mrad ").milli(out.telemetry.theta_b_rad)
                             .text(" first_tau_mNm ").milli(first_tau)
                             .text(" last_tau_mNm ").milli(out.telemetry.tau_cmd_nm)
                             .text(finite && forward ? " ok" : " BAD")
                             .text(" | step instructions median ").u32(median)
                             .text(" max ").u32(worst)
                             .text(" of ").u32(static_cast<uint32_t>(balancing))
                             .text("\n")
                             .c_str());
  }
  qemu::semihost_write(ok ? "qemu smoke: PASS\n" : "qemu smoke: FAIL\n");
  qemu::semihost_exit(ok ? 0 : 1);
}
