#include "sim_host/bus/plant_bus_node.hpp"

#include <algorithm>
#include <cmath>

#include "firmware/loop/sensor_scaling.hpp"
#include "firmware/protocol/can_id_map.hpp"
#include "firmware/protocol/imu_frames.hpp"
#include "firmware/protocol/nmt_frame.hpp"
#include "firmware/protocol/param_frames.hpp"
#include "firmware/protocol/sync_frame.hpp"
#include "firmware/protocol/telemetry_frames.hpp"

namespace twip::sim {

namespace od = protocol::odrive;

namespace {

// ODrive AXIS_ERROR_INVALID_STATE: the error an injected heartbeat fault reports.
constexpr uint32_t kInjectedAxisError = 0x00000001u;
// An id no device on this bus uses (below the 29-bit range, above the project's frames).
constexpr uint32_t kUnusedId = 0x7F0;
constexpr uint8_t kFaultDiceStream = 0x5A;
constexpr uint64_t kScheduleDiceStream = 0x5CEDu;  // the [[fault]] draws, apart from BusFaults'
constexpr int64_t kInt32Limit = 2147483647;
// What an emulated 0.6 driver answers to Get_Version: firmware 0.6.10 (hardware 0.0.0 marks
// the simulation; the firmware checks only the firmware's major.minor).
constexpr od::Version kEmulatedVersion{.fw_major = 0, .fw_minor = 6, .fw_revision = 10};

// The raw count the sensor model's value came from: value = float(raw) * lsb exactly, so
// the nearest integer of value / lsb is raw (|raw| <= 32768, the quotient is within 1e-3).
int16_t raw_from_value(float value, float lsb) {
  const double counts = std::clamp(static_cast<double>(value) / static_cast<double>(lsb), -32768.0, 32767.0);
  // std::lround's half-away-from-zero, inline (the library call was 1.5 % of a sweep's CPU):
  // counts - trunc(counts) is exact, so the tie test is too.
  if (std::isnan(counts)) return 0;  // what lround's unspecified result truncated to here
  auto n = static_cast<int32_t>(counts);
  const double frac = counts - static_cast<double>(n);
  if (frac >= 0.5) ++n;
  else if (frac <= -0.5) --n;
  return static_cast<int16_t>(n);
}

const protocol::MotorParams& motor_of(const MotorDrivers& d, int wheel) {
  return wheel == kLeftWheel ? d.params().left : d.params().right;
}

// Get_Encoder_Count as a 0.5 driver fills it: the count within one turn is the remainder.
od::EncoderCount count_message(const MotorFeedback& fb, int32_t cpr) {
  const auto in_cpr = static_cast<int32_t>(((static_cast<int64_t>(fb.shadow_count) % cpr) + cpr) % cpr);
  return od::EncoderCount{fb.shadow_count, in_cpr};
}

}  // namespace

const char* PlantBusNode::Params::validate() const {
  if (motors.validate() != nullptr) return "motors";
  if (heartbeat_every_ticks == 0) return "heartbeat_every_ticks";
  return nullptr;
}

PlantBusNode::PlantBusNode(hal::CanBus& bus, const Params& params, const BusFaults& faults, uint64_t seed)
    : bus_(bus),
      params_(params),
      drivers_(params.motors),
      faults_(faults),
      dice_(seed ^ kFaultDiceStream),
      schedule_dice_(seed ^ kScheduleDiceStream) {}

void PlantBusNode::set_schedule(const FaultSchedule& schedule, double tick_s) {
  schedule_ = schedule;
  windows_.clear();
  for (const ScheduledFault& f : schedule_) {
    const auto from = static_cast<int64_t>(std::llround(f.time_s / tick_s));
    windows_.push_back(Window{from, from + static_cast<int64_t>(std::llround(f.duration_s / tick_s))});
    // The count starts `counts` from the int32 limit it wraps at (the count at power-up is 0).
    if (f.kind == FaultKind::kEncoderWrap)
      wrap_offset_[f.wheel] = f.counts > 0 ? kInt32Limit - f.counts : -kInt32Limit - 1 - f.counts;
  }
}

const ScheduledFault* PlantBusNode::active(FaultKind kind, int wheel) const {
  if (fault_clock_ < 0) return nullptr;
  for (size_t i = 0; i < schedule_.size(); ++i) {
    const ScheduledFault& f = schedule_[i];
    if (f.kind == kind && (wheel < 0 || f.wheel < 0 || f.wheel == wheel) && in_window(i)) return &f;
  }
  return nullptr;
}

int64_t PlantBusNode::encoder_offset(int wheel) const {
  int64_t off = wrap_offset_[wheel] + reset_offset_[wheel];
  for (size_t i = 0; i < schedule_.size(); ++i) {
    const ScheduledFault& f = schedule_[i];
    if (f.kind == FaultKind::kEncoderJump && f.wheel == wheel && in_window(i)) off += f.counts;
  }
  return off;
}

void PlantBusNode::send_wire(const hal::CanFrame& frame) {
  if (bus_.send(frame) != hal::CanResult::kOk) ++counters_.send_failed;
  if (active(FaultKind::kDuplicate) != nullptr) {
    ++counters_.fault_extra;
    if (bus_.send(frame) != hal::CanResult::kOk) ++counters_.send_failed;
  }
}

void PlantBusNode::send(const hal::CanFrame& frame) {
  if (active(FaultKind::kBusOff) != nullptr) {
    ++counters_.fault_dropped;
    return;
  }
  send_wire(frame);
}

void PlantBusNode::send_sensor(uint32_t tick, const hal::CanFrame& frame, bool imu) {
  if (faulting() && faults_.sensor_loss > 0.0 && dice_.roll() < faults_.sensor_loss) {
    ++counters_.sensor_dropped;
    return;
  }
  if (const ScheduledFault* f = imu ? active(FaultKind::kImuLoss) : nullptr; f && schedule_dice_.roll() < f->loss) {
    ++counters_.sensor_dropped;
    return;
  }
  const uint32_t late = faulting() ? faults_.latency_ticks : 0u;
  if (late == 0 && delayed_.empty()) {
    if (reorder_hold_) {
      held_.push_back(frame);
    } else {
      send(frame);
    }
    return;
  }
  delayed_.emplace_back(tick + late, frame);
}

// Reorder: every other tick's sensor frames are held and go out after the next tick's.
void PlantBusNode::flush_sensors() {
  if (reorder_hold_) return;
  for (const hal::CanFrame& f : held_) send(f);
  held_.clear();
}

void PlantBusNode::update_resets() {
  for (int w = 0; w < kWheelCount; ++w) {
    const bool now = rebooting(w);
    if (now && !was_rebooting_[w]) {
      // Power gone: the axis is idle, holds no torque, and forgets its error and its mode.
      driver_[w] = Driver{};
      // When it is back its position counts from 0 again (the offsets before stay for the wrap).
      reset_offset_[w] = -(raw_count_[w] + wrap_offset_[w]);
    }
    was_rebooting_[w] = now;
  }
}

void PlantBusNode::apply_imu_faults(protocol::ImuRaw& raw) {
  const protocol::ImuRaw real = raw;
  if (active(FaultKind::kImuStuck) != nullptr) {
    stuck_held_ = true;
    raw.gyro = last_raw_.gyro;
    raw.accel = last_raw_.accel;
  } else {
    stuck_held_ = false;
  }
  if (const ScheduledFault* f = active(FaultKind::kImuJump)) {
    auto shift = [](int16_t v, double by, float lsb) {
      return static_cast<int16_t>(std::clamp(static_cast<double>(v) + std::round(by / static_cast<double>(lsb)), -32768.0, 32767.0));
    };
    raw.gyro[1] = shift(raw.gyro[1], f->gyro_radps, kGyroLsbRadps);
    raw.accel[0] = shift(raw.accel[0], f->accel_mps2, kAccelLsbMps2);
  }
  // A stuck IMU keeps repeating what it sent before the fault, not the live values.
  if (!stuck_held_) last_raw_ = real;
}

void PlantBusNode::babble() {
  const ScheduledFault* f = active(FaultKind::kBabble);
  if (f == nullptr) return;
  for (uint32_t i = 0; i < f->frames; ++i) {
    hal::CanFrame b;
    b.id = f->id;
    b.dlc = 8;
    const uint64_t bits = schedule_dice_.next();
    for (int k = 0; k < 8; ++k) b.data[k] = static_cast<uint8_t>(bits >> (8 * k));
    ++counters_.fault_extra;
    if (bus_.send(b) != hal::CanResult::kOk) ++counters_.send_failed;  // another node: not our bus-off
  }
}

void PlantBusNode::send_heartbeats(uint32_t tick) {
  if (tick % params_.heartbeat_every_ticks != 0) return;
  for (int w = 0; w < kWheelCount; ++w) {
    const bool left = w == kLeftWheel;
    if (left && faulting() && faults_.heartbeat_missing) continue;
    if (rebooting(w)) continue;
    Driver& d = driver_[w];
    if (left && faulting() && faults_.heartbeat_error && d.error == 0) {
      // An ODrive that latches an axis error drops the axis to idle.
      d.error = kInjectedAxisError;
      d.state = od::AxisState::kIdle;
    }
    od::Heartbeat hb;
    hb.axis_error = d.error;
    hb.axis_state = d.state;
    hb.trajectory_done = true;  // no trajectory running: both generations report it done
    send(od::encode(motor_of(drivers_, w).node_id, hb, generation()));
  }
}

void PlantBusNode::send_garbage() {
  hal::CanFrame bad = od::encode(motor_of(drivers_, kLeftWheel).node_id, od::EncoderEstimates{});
  bad.dlc = 3;  // a truncated driver message: the firmware must count and drop it
  send(bad);
  hal::CanFrame unknown;
  unknown.id = kUnusedId;
  unknown.dlc = 2;
  send(unknown);
}

void PlantBusNode::publish(uint32_t tick, const SensorFrame& frame, bool sync) {
  for (auto& d : driver_) d.torque_seen = false;
  trace_.complete = false;
  trace_parts_ = 0;
  update_resets();
  reorder_hold_ = active(FaultKind::kReorder) != nullptr && !reorder_hold_ && held_.empty();

  for (int w = 0; w < kWheelCount; ++w) {
    if (!frame.wheel[w].fresh) continue;
    MotorFeedback fb = drivers_.feedback(w, frame.wheel[w]);
    raw_count_[w] = fb.shadow_count;
    if (const int64_t off = encoder_offset(w); off != 0) {
      // The driver's count runs modulo 2^32, its position estimate is a float of turns.
      fb.shadow_count = static_cast<int32_t>(static_cast<uint32_t>(fb.shadow_count) + static_cast<uint32_t>(off));
      fb.pos_turns = static_cast<float>(static_cast<double>(fb.pos_turns) +
                                        static_cast<double>(off) / motor_of(drivers_, w).encoder_cpr);
    }
    // A step of more than half the int32 range is the count wrapping (it moves by far less a tick).
    const int64_t step = static_cast<int64_t>(fb.shadow_count) - feedback_[w].shadow_count;
    if (step > kInt32Limit || step < -kInt32Limit) ++counters_.encoder_wraps;
    feedback_[w] = fb;
    if (rebooting(w)) continue;
    const uint8_t node = motor_of(drivers_, w).node_id;
    // 0.5: Get_Encoder_Count configured cyclic (encoder_count_rate_ms) before the estimates.
    if (generation() == od::Generation::k05)
      send_sensor(tick, od::encode(node, count_message(fb, motor_of(drivers_, w).encoder_cpr)), false);
    send_sensor(tick, od::encode(node, od::EncoderEstimates{fb.pos_turns, fb.velocity_turns_per_s}), false);
  }
  if (frame.imu.fresh) {
    protocol::ImuRaw raw;
    for (size_t i = 0; i < 3; ++i) {
      raw.gyro[i] = raw_from_value(frame.imu.gyro_radps[i], kGyroLsbRadps);
      raw.accel[i] = raw_from_value(frame.imu.accel_mps2[i], kAccelLsbMps2);
    }
    raw.sequence = static_cast<uint16_t>(tick);
    apply_imu_faults(raw);
    send_sensor(tick, protocol::encode_imu_gyro(raw), true);
    send_sensor(tick, protocol::encode_imu_accel(raw), true);
  }
  flush_sensors();
  // Late frames of earlier ticks that are due now, in the order they were taken.
  while (!delayed_.empty() && delayed_.front().first <= tick) {
    send(delayed_.front().second);
    delayed_.pop_front();
  }
  send_heartbeats(tick);
  if (faulting() && faults_.garbage_every_ticks > 0 && tick % faults_.garbage_every_ticks == 0) send_garbage();
  babble();
  // SYNC is the lockstep clock, modelled apart from the faulted controller: bus-off keeps it.
  sync_sent_ = sync && active(FaultKind::kSyncPause) == nullptr;
  if (sync_sent_) send_wire(protocol::encode_sync(protocol::Sync{tick}));
  if (sync && !sync_sent_) ++counters_.fault_dropped;
}

bool PlantBusNode::take_driver(const hal::CanFrame& frame) {
  for (int w = 0; w < kWheelCount; ++w) {
    const uint8_t node = motor_of(drivers_, w).node_id;
    if (frame.extended || od::node_of(frame.id) != node) continue;
    Driver& d = driver_[w];
    const auto cmd = static_cast<od::Cmd>(od::cmd_of(frame.id));
    if (active(FaultKind::kBusOff) != nullptr || rebooting(w)) {
      // Never reaches the driver; the lockstep wait still counts the firmware's answer.
      if (cmd == od::Cmd::kSetInputTorque) d.torque_seen = true;
      ++counters_.fault_dropped;
      return true;
    }
    // 0.5 reserves cmd 0x00 for CANopen NMT and ignores it silently, as the real driver does.
    if (cmd == od::Cmd::kGetVersion && generation() == od::Generation::k05) return true;
    if (!od::has_message(generation(), cmd)) return false;
    switch (cmd) {
      case od::Cmd::kSetInputTorque:
        if (const auto m = od::decode_set_input_torque(frame, node); m.ok()) {
          d.torque_seen = true;
          const ScheduledFault* lost = active(FaultKind::kTorqueLoss, w);
          if (faulting() && faults_.torque_loss > 0.0 && dice_.roll() < faults_.torque_loss) {
            ++counters_.torque_dropped;
          } else if (lost != nullptr && schedule_dice_.roll() < lost->loss) {
            ++counters_.torque_dropped;
          } else {
            d.input_torque_nm = m.value.torque_nm;
          }
          return true;
        }
        break;
      case od::Cmd::kSetAxisState:
        if (const auto m = od::decode_set_axis_state(frame, node); m.ok()) {
          // A latched error keeps the axis idle until the driver is reset.
          const bool closed = m.value.requested == od::AxisState::kClosedLoopControl;
          d.state = (closed && d.error != 0) ? od::AxisState::kIdle : m.value.requested;
          d.idle_requested = m.value.requested == od::AxisState::kIdle;
          return true;
        }
        break;
      case od::Cmd::kSetControllerMode:
        if (const auto m = od::decode_set_controller_mode(frame, node); m.ok()) {
          d.torque_mode = m.value.control_mode == od::ControlMode::kTorque;
          return true;
        }
        break;
      case od::Cmd::kEstop:
        if (od::decode_estop(frame, node).ok()) {
          // ODrive latches ESTOP_REQUESTED, and the error drops the axis to idle.
          d.error |= od::estop_error(generation());
          d.state = od::AxisState::kIdle;
          return true;
        }
        break;
      case od::Cmd::kGetVersion:
        if (od::is_request(frame, node, cmd, generation())) {
          send(od::encode(node, kEmulatedVersion));
          return true;
        }
        break;
      case od::Cmd::kGetEncoderCount:
        if (od::is_request(frame, node, cmd, generation())) {
          send(od::encode(node, count_message(feedback_[w], motor_of(drivers_, w).encoder_cpr)));
          return true;
        }
        break;
      case od::Cmd::kGetEncoderEstimates:
        if (od::is_request(frame, node, cmd, generation())) {
          send(od::encode(node, od::EncoderEstimates{feedback_[w].pos_turns, feedback_[w].velocity_turns_per_s}));
          return true;
        }
        break;
      default:
        return false;
    }
    ++counters_.malformed_frames;
    return true;
  }
  return false;
}

bool PlantBusNode::take_trace(const hal::CanFrame& frame) {
  if (frame.extended) return false;
  bool ok = false;
  uint8_t part = 0;
  switch (frame.id) {
    case protocol::kTraceReferenceId: {
      const auto m = protocol::decode_trace_reference(frame);
      if ((ok = m.ok())) trace_.reference = m.value;
      part = 1;
      break;
    }
    case protocol::kTraceEstimateId: {
      const auto m = protocol::decode_trace_estimate(frame);
      if ((ok = m.ok())) trace_.estimate = m.value;
      part = 2;
      break;
    }
    case protocol::kTracePositionId: {
      const auto m = protocol::decode_trace_position(frame);
      if ((ok = m.ok())) trace_.position = m.value;
      part = 4;
      break;
    }
    case protocol::kTraceCommandId: {
      const auto m = protocol::decode_trace_command(frame);
      if ((ok = m.ok())) trace_.command = m.value;
      part = 8;
      break;
    }
    case protocol::kTraceYawId: {
      const auto m = protocol::decode_trace_yaw(frame);
      if ((ok = m.ok())) trace_.yaw = m.value;
      part = 16;
      break;
    }
    case protocol::kTelemetryStateId:
      ok = protocol::decode_telemetry_state(frame).ok();
      break;
    case protocol::kTelemetryTorqueId:
      ok = protocol::decode_telemetry_torque(frame).ok();
      break;
    case protocol::kTelemetryTimingId:
      ok = protocol::decode_telemetry_timing(frame).ok();
      break;
    case protocol::kTelemetryStatusId: {
      const auto m = protocol::decode_telemetry_status(frame);
      if ((ok = m.ok())) status_ = m.value;
      break;
    }
    case protocol::kTelemetryLinkId:
      ok = protocol::decode_telemetry_link(frame).ok();
      break;
    case protocol::kParamResponseId:  // the firmware answering a parameter host (twip-param)
      ok = protocol::decode_param_response(frame).ok();
      break;
    default:
      return false;
  }
  if (!ok) {
    ++counters_.malformed_frames;
    return true;
  }
  trace_parts_ = static_cast<uint8_t>(trace_parts_ | part);
  trace_.complete = trace_parts_ == 0x1F;
  return true;
}

void PlantBusNode::take(const hal::CanFrame& frame) {
  if (tap_) tap_(frame);
  if (take_driver(frame) || take_trace(frame)) return;
  ++counters_.unknown_frames;
}

PlantBusNode::Wait PlantBusNode::wait_torques(uint32_t timeout_us) {
  if (!sync_sent_) {
    // No SYNC, no firmware tick: nothing to wait for; take what the firmware had sent.
    drain();
    return Wait::kTorques;
  }
  hal::CanFrame frame;
  while (!(driver_[kLeftWheel].torque_seen && driver_[kRightWheel].torque_seen)) {
    switch (bus_.receive(frame, timeout_us)) {
      case hal::CanResult::kOk:
        take(frame);
        break;
      case hal::CanResult::kTimeout:
        return Wait::kTimeout;
      default:
        return Wait::kBusError;
    }
  }
  return Wait::kTorques;
}

void PlantBusNode::drain() {
  while (take_one(0)) {
  }
}

bool PlantBusNode::take_one(uint32_t timeout_us) {
  hal::CanFrame frame;
  if (bus_.receive(frame, timeout_us) != hal::CanResult::kOk) return false;
  take(frame);
  return true;
}

void PlantBusNode::send_stop() { send(protocol::encode_nmt(protocol::Nmt{protocol::NmtCommand::kStop, 0})); }

bool PlantBusNode::armed() const {
  return std::all_of(driver_.begin(), driver_.end(), [](const Driver& d) {
    return d.torque_mode && d.state == od::AxisState::kClosedLoopControl;
  });
}

bool PlantBusNode::all_idle() const {
  return std::none_of(driver_.begin(), driver_.end(),
                      [](const Driver& d) { return d.state == od::AxisState::kClosedLoopControl; });
}

bool PlantBusNode::idled() const {
  return std::all_of(driver_.begin(), driver_.end(), [](const Driver& d) { return d.idle_requested; });
}

std::array<float, kWheelCount> PlantBusNode::motor_torque_nm() const {
  std::array<float, kWheelCount> t{};
  for (int w = 0; w < kWheelCount; ++w) {
    const Driver& d = driver_[w];
    if (d.torque_mode && d.state == od::AxisState::kClosedLoopControl) t[w] = d.input_torque_nm;
  }
  return t;
}

}  // namespace twip::sim
