#pragma once
// The two ODrive CANSimple wheel drivers behind hal::WheelMotors, shared by the board and
// the Linux firmware. A driver whose heartbeat is older than heartbeat_timeout_ticks, or
// that reports an axis error, is a driver_fault. Templated on the bus so that the board's
// calls into its (final) BxCan are direct: no virtual call on the tick's path, and the
// stack analysis (image_report.py) sees every callee. Any hal::CanBus works as Bus.
//
// Two ways to feed it: read() drains the bus itself (a bus that carries only the motors),
// or the owner of a shared bus hands every frame to accept() and calls collect() once per
// tick (what read() does after draining).

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/motor_mapping.hpp"
#include "firmware/protocol/odrive_cansimple.hpp"
#include "hal/can_bus.hpp"
#include "hal/wheel_motors.hpp"

namespace twip::app {

struct CanSimpleMotorsParams {
  std::array<protocol::MotorParams, kWheelCount> motor{protocol::left_motor_defaults(),
                                                       protocol::right_motor_defaults()};
  uint32_t heartbeat_timeout_ticks = 300;  // ticks (300 ms at 1 kHz; ODrive beats every 100 ms)
  uint32_t max_frames_per_read = 32;       // bound on frames drained per tick by read()

  const char* validate() const;
};

// What accept() did with a frame.
enum class FrameUse : uint8_t {
  kTaken = 0,      // a driver message of one of our nodes, decoded
  kMalformed = 1,  // one of our nodes' ids, but the decoder rejected it (counted, dropped)
  kNotOurs = 2,    // another node's id, or a command we send rather than receive
};

template <typename Bus>
class CanSimpleMotors final : public hal::WheelMotors {
 public:
  CanSimpleMotors(Bus& bus, const CanSimpleMotorsParams& params) : bus_(bus), params_(params) {
    // Until a first heartbeat arrives, a driver counts as missing.
    ticks_since_heartbeat_.fill(params_.heartbeat_timeout_ticks);
  }

  void arm() override {
    namespace od = protocol::odrive;
    for (const auto& m : params_.motor) {
      bus_.send(od::encode(m.node_id, od::SetControllerMode{od::ControlMode::kTorque,
                                                            od::InputMode::kPassthrough}));
      bus_.send(od::encode(m.node_id, od::SetAxisState{od::AxisState::kClosedLoopControl}));
    }
  }

  void idle() override {
    namespace od = protocol::odrive;
    for (size_t w = 0; w < kWheelCount; ++w) {
      send_torque(w, 0.0f);
      bus_.send(od::encode(params_.motor[w].node_id, od::SetAxisState{od::AxisState::kIdle}));
    }
  }

  void write(const ActuatorCommand& command) override {
    for (size_t w = 0; w < kWheelCount; ++w) send_torque(w, command.enable ? command.torque_nm[w] : 0.0f);
  }

  std::array<WheelSample, kWheelCount> read() override {
    hal::CanFrame frame;
    for (uint32_t i = 0; i < params_.max_frames_per_read; ++i) {
      if (bus_.receive(frame, 0) != hal::CanResult::kOk) break;
      if (accept(frame) == FrameUse::kNotOurs) ++unexpected_frames_;
    }
    return collect();
  }

  FrameUse accept(const hal::CanFrame& frame) {
    namespace od = protocol::odrive;
    for (size_t w = 0; w < kWheelCount; ++w) {
      const auto& m = params_.motor[w];
      if (frame.extended || od::node_of(frame.id) != m.node_id) continue;
      switch (static_cast<od::Cmd>(od::cmd_of(frame.id))) {
        case od::Cmd::kHeartbeat:
          if (const auto hb = od::decode_heartbeat(frame, m.node_id); hb.ok()) {
            ticks_since_heartbeat_[w] = 0;
            axis_error_[w] = hb.value.axis_error != 0;
            axis_state_[w] = hb.value.axis_state;
            return FrameUse::kTaken;
          }
          return malformed();
        case od::Cmd::kGetEncoderEstimates:
          // A finite motor rate can still overflow in wheel units (3e38 turns/s times 2 pi):
          // the loop is never handed a rate it cannot use.
          if (const auto est = od::decode_encoder_estimates(frame, m.node_id);
              est.ok() && std::isfinite(protocol::wheel_rate_from_motor(m, est.value.vel_turns_per_s))) {
            motor_vel_turns_per_s_[w] = est.value.vel_turns_per_s;
            return FrameUse::kTaken;
          }
          return malformed();
        case od::Cmd::kGetEncoderCount:
          if (const auto cnt = od::decode_encoder_count(frame, m.node_id); cnt.ok()) {
            shadow_count_[w] = cnt.value.shadow_count;
            count_fresh_[w] = true;
            return FrameUse::kTaken;
          }
          return malformed();
        default:
          return FrameUse::kNotOurs;
      }
    }
    return FrameUse::kNotOurs;
  }

  // The tick's samples from what accept() took since the previous call: a wheel is fresh
  // when its count arrived (the count is what odometry integrates; the velocity is the
  // latest estimate the driver sent).
  std::array<WheelSample, kWheelCount> collect() {
    std::array<WheelSample, kWheelCount> out{};
    for (size_t w = 0; w < kWheelCount; ++w) {
      if (count_fresh_[w]) {
        latest_[w] = protocol::wheel_sample_from_motor(params_.motor[w], shadow_count_[w],
                                                       motor_vel_turns_per_s_[w]);
      }
      out[w] = latest_[w];
      out[w].fresh = count_fresh_[w];
      out[w].driver_fault = axis_error_[w] || heartbeat_missing(w);
      count_fresh_[w] = false;
      // A beat taken this tick is age 0 here; the age counts the ticks collected since.
      if (!heartbeat_missing(w)) ++ticks_since_heartbeat_[w];
    }
    return out;
  }

  // Both drivers beat recently, without error, in closed-loop control (armed).
  bool closed_loop() const {
    for (size_t w = 0; w < kWheelCount; ++w) {
      if (axis_error_[w] || heartbeat_missing(w) ||
          axis_state_[w] != protocol::odrive::AxisState::kClosedLoopControl) {
        return false;
      }
    }
    return true;
  }

  uint32_t unexpected_frames() const { return unexpected_frames_; }
  uint32_t malformed_frames() const { return malformed_frames_; }

 private:
  FrameUse malformed() {
    ++malformed_frames_;
    return FrameUse::kMalformed;
  }
  bool heartbeat_missing(size_t w) const {
    return ticks_since_heartbeat_[w] >= params_.heartbeat_timeout_ticks;
  }
  void send_torque(size_t wheel, float wheel_torque_nm) {
    const auto& m = params_.motor[wheel];
    bus_.send(protocol::odrive::encode(
        m.node_id, protocol::odrive::SetInputTorque{protocol::motor_torque_from_wheel(m, wheel_torque_nm)}));
  }

  Bus& bus_;
  CanSimpleMotorsParams params_;
  std::array<WheelSample, kWheelCount> latest_{};
  std::array<int32_t, kWheelCount> shadow_count_{};
  std::array<float, kWheelCount> motor_vel_turns_per_s_{};
  std::array<bool, kWheelCount> count_fresh_{};
  std::array<uint32_t, kWheelCount> ticks_since_heartbeat_{};
  std::array<bool, kWheelCount> axis_error_{};
  std::array<protocol::odrive::AxisState, kWheelCount> axis_state_{};
  uint32_t unexpected_frames_ = 0;
  uint32_t malformed_frames_ = 0;
};

}  // namespace twip::app
