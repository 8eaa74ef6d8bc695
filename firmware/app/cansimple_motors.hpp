#pragma once
// The two ODrive CANSimple wheel drivers behind hal::WheelMotors, shared by the board and
// the Linux firmware. A driver whose heartbeat is older than heartbeat_timeout_s, or
// that reports an axis error, is a driver_fault. The drivers' firmware generation is a
// setting (Params::generation): it picks the heartbeat layout and the wheel's position
// message (0.5: Get_Encoder_Count 0x0A, configured cyclic on the driver; 0.6: the position
// of Get_Encoder_Estimates 0x09, the only cyclic encoder message 0.6 has). arm() also asks
// each driver for Get_Version (0x00, which only 0.6 answers). A heartbeat that does not fit
// the configured layout, or a version reply that is not 0.6.x (or any reply on a 0.5
// setting), refuses the driver for good (layout_refused(): a driver_fault no later frame
// clears), so a device of another generation is never driven on a guess. Templated on the bus so that the board's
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

#include "firmware/loop/ticks.hpp"
#include "firmware/protocol/motor_mapping.hpp"
#include "firmware/protocol/odrive_cansimple.hpp"
#include "hal/can_bus.hpp"
#include "hal/wheel_motors.hpp"

namespace twip::app {

struct CanSimpleMotorsParams {
  std::array<protocol::MotorParams, kWheelCount> motor{protocol::left_motor_defaults(),
                                                       protocol::right_motor_defaults()};
  float dt_s = 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ);  // s, the tick collect() is called at
  float heartbeat_timeout_s = 0.3f;   // s without a heartbeat before a driver is missing (ODrive beats every 0.1 s)
  uint32_t max_frames_per_read = 32;  // bound on frames drained per tick by read()
  protocol::odrive::Generation generation = protocol::odrive::Generation::k06;  // drivers' firmware (default 0.6)

  // nullptr, or the bad field ("heartbeat_timeout_s": under half a tick of dt_s, or over an hour).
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
  CanSimpleMotors(Bus& bus, const CanSimpleMotorsParams& params)
      : bus_(bus), params_(params), timeout_ticks_(ticks_of(params.heartbeat_timeout_s, params.dt_s)) {
    // Until a first heartbeat arrives, a driver counts as missing.
    ticks_since_heartbeat_.fill(timeout_ticks_);
  }

  void arm() override {
    namespace od = protocol::odrive;
    for (const auto& m : params_.motor) {
      bus_.send(od::encode_request(m.node_id, od::Cmd::kGetVersion));
      bus_.send(od::encode(m.node_id, od::SetControllerMode{od::ControlMode::kTorque,
                                                            od::InputMode::kPassthrough}));
      bus_.send(od::encode(m.node_id, od::SetAxisState{od::AxisState::kClosedLoopControl}));
    }
    seen_closed_loop_ = {};
    left_closed_loop_ = {};
  }

  void idle() override {
    namespace od = protocol::odrive;
    for (size_t w = 0; w < kWheelCount; ++w) {
      send_torque(w, 0.0f);
      bus_.send(od::encode(params_.motor[w].node_id, od::SetAxisState{od::AxisState::kIdle}));
    }
    seen_closed_loop_ = {};
    left_closed_loop_ = {};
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
      const auto cmd = static_cast<od::Cmd>(od::cmd_of(frame.id));
      if (cmd == od::Cmd::kGetVersion) return take_version(w, frame);
      if (!od::has_message(params_.generation, cmd)) return FrameUse::kNotOurs;
      switch (cmd) {
        case od::Cmd::kHeartbeat:
          return take_heartbeat(w, frame);
        case od::Cmd::kGetEncoderEstimates:
          // A finite motor rate can still overflow in wheel units (3e38 turns/s times 2 pi):
          // the loop is never handed a rate it cannot use.
          if (const auto est = od::decode_encoder_estimates(frame, m.node_id);
              est.ok() && std::isfinite(protocol::wheel_rate_from_motor(m, est.value.vel_turns_per_s))) {
            motor_vel_turns_per_s_[w] = est.value.vel_turns_per_s;
            if (params_.generation == od::Generation::k06) {
              shadow_count_[w] = protocol::motor_count_from_pos_turns(m, est.value.pos_turns);
              count_fresh_[w] = true;
            }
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
  // when its position arrived (the count odometry integrates: 0x0A on 0.5, 0x09's position
  // on 0.6; the velocity is the latest estimate the driver sent).
  std::array<WheelSample, kWheelCount> collect() {
    std::array<WheelSample, kWheelCount> out{};
    for (size_t w = 0; w < kWheelCount; ++w) {
      if (count_fresh_[w]) {
        latest_[w] = protocol::wheel_sample_from_motor(params_.motor[w], shadow_count_[w],
                                                       motor_vel_turns_per_s_[w]);
      }
      out[w] = latest_[w];
      out[w].fresh = count_fresh_[w];
      out[w].driver_fault = axis_error_[w] || heartbeat_missing(w) || refused_[w].refused || left_closed_loop_[w];
      count_fresh_[w] = false;
      // A beat taken this tick is age 0 here; the age counts the ticks collected since.
      if (!heartbeat_missing(w)) ++ticks_since_heartbeat_[w];
    }
    return out;
  }

  // Both drivers beat recently, without error, in closed-loop control (armed).
  bool closed_loop() const {
    for (size_t w = 0; w < kWheelCount; ++w) {
      if (axis_error_[w] || heartbeat_missing(w) || refused_[w].refused ||
          axis_state_[w] != protocol::odrive::AxisState::kClosedLoopControl) {
        return false;
      }
    }
    return true;
  }

  // The first heartbeat of a wheel's driver that did not fit the configured generation's
  // layout (refused is false while none came): what a start-up message names.
  struct LayoutRefusal {
    bool refused = false;
    bool by_version = false;  // a Get_Version reply (else a heartbeat) was the reason
    hal::CanFrame frame{};    // the frame refused
  };
  const LayoutRefusal& layout_refused(size_t wheel) const { return refused_[wheel]; }
  protocol::odrive::Generation generation() const { return params_.generation; }
  // heartbeat_timeout_s in ticks of dt_s (0 for params that fail validate(): always missing).
  uint32_t heartbeat_timeout_ticks() const { return timeout_ticks_; }

  // Heartbeats that reported closed-loop control, both drivers (a FAULT idles them again
  // when one still does: the first idle request may have been lost).
  uint32_t closed_loop_beats() const { return closed_loop_beats_; }
  // A driver that reported closed loop since arm() and then another state unasked (it
  // rebooted, or dropped out on its own): a driver_fault until the next arm() or idle().
  bool left_closed_loop(size_t wheel) const { return left_closed_loop_[wheel]; }

  uint32_t unexpected_frames() const { return unexpected_frames_; }
  uint32_t malformed_frames() const { return malformed_frames_; }

 private:
  FrameUse malformed() {
    ++malformed_frames_;
    return FrameUse::kMalformed;
  }
  FrameUse take_heartbeat(size_t w, const hal::CanFrame& frame) {
    namespace od = protocol::odrive;
    const auto hb = od::decode_heartbeat(frame, params_.motor[w].node_id, params_.generation);
    if (hb.error == protocol::DecodeError::kBadValue) refuse(w, false, frame);
    if (!hb.ok()) return malformed();
    ticks_since_heartbeat_[w] = 0;
    const auto& v = hb.value;
    axis_error_[w] = v.axis_error != 0 || v.motor_error || v.encoder_error || v.controller_error;
    axis_state_[w] = v.axis_state;
    if (v.axis_state == od::AxisState::kClosedLoopControl) {
      seen_closed_loop_[w] = true;
      ++closed_loop_beats_;
    } else if (seen_closed_loop_[w]) {
      left_closed_loop_[w] = true;
    }
    return FrameUse::kTaken;
  }
  FrameUse take_version(size_t w, const hal::CanFrame& frame) {
    namespace od = protocol::odrive;
    if (frame.remote) return FrameUse::kNotOurs;  // another master's request
    const auto v = od::decode_version(frame, params_.motor[w].node_id);
    if (!v.ok()) return malformed();
    const bool is06 = v.value.fw_major == 0 && v.value.fw_minor == 6;
    if (params_.generation != od::Generation::k06 || !is06) refuse(w, true, frame);
    return FrameUse::kTaken;
  }
  void refuse(size_t w, bool by_version, const hal::CanFrame& frame) {
    if (!refused_[w].refused) refused_[w] = {true, by_version, frame};
  }
  bool heartbeat_missing(size_t w) const {
    return ticks_since_heartbeat_[w] >= timeout_ticks_;
  }
  void send_torque(size_t wheel, float wheel_torque_nm) {
    const auto& m = params_.motor[wheel];
    bus_.send(protocol::odrive::encode(
        m.node_id, protocol::odrive::SetInputTorque{protocol::motor_torque_from_wheel(m, wheel_torque_nm)}));
  }

  Bus& bus_;
  CanSimpleMotorsParams params_;
  uint32_t timeout_ticks_;  // heartbeat_timeout_s in ticks of dt_s, derived once
  std::array<WheelSample, kWheelCount> latest_{};
  std::array<int32_t, kWheelCount> shadow_count_{};
  std::array<float, kWheelCount> motor_vel_turns_per_s_{};
  std::array<bool, kWheelCount> count_fresh_{};
  std::array<uint32_t, kWheelCount> ticks_since_heartbeat_{};
  std::array<bool, kWheelCount> axis_error_{};
  std::array<protocol::odrive::AxisState, kWheelCount> axis_state_{};
  std::array<LayoutRefusal, kWheelCount> refused_{};
  std::array<bool, kWheelCount> seen_closed_loop_{};
  std::array<bool, kWheelCount> left_closed_loop_{};
  uint32_t closed_loop_beats_ = 0;
  uint32_t unexpected_frames_ = 0;
  uint32_t malformed_frames_ = 0;
};

}  // namespace twip::app
