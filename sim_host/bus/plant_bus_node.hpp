#pragma once
// The plant's side of the CAN bus: the two ODrive CANSimple drivers of the configured
// firmware generation (heartbeat layout; encoder count and estimates on 0.5, estimates only
// on 0.6; axis state, controller mode, input torque; Estop latching ESTOP_REQUESTED;
// requests as remote frames, and on 0.6 as zero-length frames too, answered with the
// values of the cyclic frames), the IMU and the lockstep
// SYNC, on any hal::CanBus (UDP tunnel, SocketCAN, loopback, or a QEMU board's SLCAN).
// Values go through the same conversions as the in-process loop (sim_host/sil/
// motor_drivers.hpp, IMU int16 at the LSBs of firmware/loop/sensor_scaling.hpp), so the
// firmware receives bit-identical floats.
//
// One tick, plant as time master (platform/linux/README.md, lockstep):
//   node.publish(k, sensors.update(x, kin), true);   // encoder, IMU, heartbeat, SYNC(k) last
//   node.wait_torques(1'000'000);                     // both Set_Input_Torque of tick k
//   plant.step(node.wheel_torque_nm());
// Free-running, the caller publishes on its own clock (sync = false) and calls drain().

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <utility>
#include <vector>

#include "firmware/protocol/imu_frames.hpp"
#include "firmware/protocol/odrive_cansimple.hpp"
#include "firmware/protocol/telemetry_frames.hpp"
#include "firmware/protocol/trace_frames.hpp"
#include "hal/can_bus.hpp"
#include "hal/types/control_output.hpp"
#include "hal/types/sensor_frame.hpp"
#include "sim_host/bus/bus_faults.hpp"
#include "sim_host/sil/motor_drivers.hpp"

namespace twip::sim {

// What the firmware reported of a tick in its trace frames (trace_frames.hpp).
struct FirmwareTrace {
  protocol::TraceReference reference{};
  protocol::TraceEstimate estimate{};
  protocol::TracePosition position{};
  protocol::TraceCommand command{};
  protocol::TraceYaw yaw{};
  bool complete = false;  // all four frames arrived since the last publish()
};

struct PlantBusCounters {
  uint64_t malformed_frames = 0;   // one of our ids, rejected by its decoder
  uint64_t unknown_frames = 0;     // an id no emulated device listens to
  uint64_t sensor_dropped = 0;     // sensor frames not sent (fault injection)
  uint64_t torque_dropped = 0;     // torque frames ignored (fault injection)
  uint64_t send_failed = 0;        // sends the bus refused
  uint64_t fault_dropped = 0;      // frames a scheduled fault kept off the bus (bus-off, a
                                   // rebooting driver, SYNC paused) or ignored on arrival
  uint64_t fault_extra = 0;        // frames a scheduled fault added (duplicates, a babbler)
  uint64_t encoder_wraps = 0;      // a driver's count passed the int32 limit
};

class PlantBusNode {
 public:
  struct Params {
    MotorDrivers::Params motors{};         // mounting, gear, encoder resolution of both drivers
    uint32_t heartbeat_every_ticks = 100;  // ticks between heartbeats (ODrive: 100 ms)

    const char* validate() const;  // nullptr, or "motors" / "heartbeat_every_ticks"
  };

  PlantBusNode(hal::CanBus& bus, const Params& params, const BusFaults& faults, uint64_t seed);

  // Faults act only while active (the caller switches them on, e.g. some time after release).
  void set_faults_active(bool active) { faults_active_ = active; }

  // A scenario's [[fault]] entries, acting on the clock set_fault_clock() gives, their
  // times rounded to whole ticks of `tick_s`; the encoder_wrap entries apply from now on.
  void set_schedule(const FaultSchedule& schedule, double tick_s);
  // Ticks since release of the tick about to be published (< 0: not released yet).
  void set_fault_clock(int64_t ticks_since_release) { fault_clock_ = ticks_since_release; }
  // The last publish() sent SYNC: the lockstep firmware runs a tick and answers it.
  bool sync_sent() const { return sync_sent_; }

  // The frames of tick `tick` from the sensor models' frame; SYNC(tick) last when `sync`.
  void publish(uint32_t tick, const SensorFrame& frame, bool sync);

  enum class Wait : uint8_t { kTorques = 0, kTimeout = 1, kBusError = 2 };
  // Lockstep: takes frames until both drivers got a Set_Input_Torque since publish();
  // `timeout_us` bounds each silence.
  Wait wait_torques(uint32_t timeout_us);
  // Takes what has arrived, without waiting.
  void drain();
  // Takes one frame, waiting up to `timeout_us`; false if none came.
  bool take_one(uint32_t timeout_us);
  // NMT Stop to all nodes: the run is over.
  void send_stop();
  // A frame of another device the plant's side hosts (the operator's remote); a refused
  // send is counted.
  void send_frame(const hal::CanFrame& frame) { send(frame); }
  // Every frame taken from the bus, before the emulated devices see it (twip-plant relays
  // the firmware's telemetry to the operator's link with it).
  void set_tap(std::function<void(const hal::CanFrame&)> tap) { tap_ = std::move(tap); }

  // Both axes in closed-loop torque control, as the firmware commanded.
  bool armed() const;
  // No axis in closed-loop control (both idle, or never armed).
  bool all_idle() const;
  // Both axes commanded to idle since the last arming.
  bool idled() const;
  // Motor torque each driver applies now: its held input in closed loop, else zero.
  std::array<float, kWheelCount> motor_torque_nm() const;
  const FirmwareTrace& trace() const { return trace_; }
  // The firmware's last Telemetry_Status (its arm_ready is the operator's ready light).
  const protocol::TelemetryStatus& status() const { return status_; }
  const PlantBusCounters& counters() const { return counters_; }
  const MotorDrivers& drivers() const { return drivers_; }
  protocol::odrive::Generation generation() const { return drivers_.params().generation; }
  // A driver's latched axis error (ESTOP_REQUESTED after Estop, the injected fault).
  uint32_t axis_error(int wheel) const { return driver_[wheel].error; }

 private:
  struct Driver {
    protocol::odrive::AxisState state = protocol::odrive::AxisState::kIdle;
    bool torque_mode = false;
    uint32_t error = 0;
    float input_torque_nm = 0.0f;
    bool torque_seen = false;  // a Set_Input_Torque arrived since publish()
    bool idle_requested = false;
  };

  void send(const hal::CanFrame& frame);
  void send_wire(const hal::CanFrame& frame);  // past the plant's controller: duplicates only
  void send_sensor(uint32_t tick, const hal::CanFrame& frame, bool imu);
  void flush_sensors();
  void apply_imu_faults(protocol::ImuRaw& raw);
  void update_resets();
  void babble();
  const ScheduledFault* active(FaultKind kind, int wheel = -1) const;
  bool rebooting(int wheel) const { return active(FaultKind::kDriverReset, wheel) != nullptr; }
  int64_t encoder_offset(int wheel) const;
  void send_heartbeats(uint32_t tick);
  void send_garbage();
  void take(const hal::CanFrame& frame);
  bool take_driver(const hal::CanFrame& frame);
  bool take_trace(const hal::CanFrame& frame);
  bool faulting() const { return faults_active_ && faults_.any(); }

  hal::CanBus& bus_;
  Params params_;
  MotorDrivers drivers_;
  BusFaults faults_;
  FaultDice dice_;
  bool faults_active_ = false;
  std::array<Driver, kWheelCount> driver_{};
  std::array<MotorFeedback, kWheelCount> feedback_{};       // latest, for remote requests
  std::deque<std::pair<uint32_t, hal::CanFrame>> delayed_;  // (due tick, frame)
  FirmwareTrace trace_{};
  protocol::TelemetryStatus status_{};
  uint8_t trace_parts_ = 0;
  PlantBusCounters counters_{};
  std::function<void(const hal::CanFrame&)> tap_;

  struct Window {
    int64_t from = 0;  // first tick after release the fault acts on
    int64_t until = 0; // first tick it no longer does
  };
  bool in_window(size_t i) const { return fault_clock_ >= windows_[i].from && fault_clock_ < windows_[i].until; }

  FaultSchedule schedule_;
  std::vector<Window> windows_;  // one per schedule_ entry
  FaultDice schedule_dice_;
  int64_t fault_clock_ = -1;
  bool sync_sent_ = false;
  bool reorder_hold_ = false;                      // this tick's sensor frames are held back
  std::vector<hal::CanFrame> held_;                // reorder: the held tick's frames
  std::array<bool, kWheelCount> was_rebooting_{};  // a reset was under way at the last publish
  std::array<int64_t, kWheelCount> reset_offset_{};  // counts that put a reset driver's position at 0
  std::array<int64_t, kWheelCount> wrap_offset_{};   // encoder_wrap's counts
  std::array<int64_t, kWheelCount> raw_count_{};     // the driver's count before offsets, last publish
  bool stuck_held_ = false;
  protocol::ImuRaw last_raw_{};  // the IMU sample sent last tick (imu_stuck repeats it)
};

}  // namespace twip::sim
