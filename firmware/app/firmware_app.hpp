#pragma once
// FirmwareApp: the firmware as one loop over the HAL on a CAN bus that carries the two
// ODrive drivers, the operator's drive commands and (in lockstep) the time master's SYNC,
// with an IMU that is either on that bus (CanImu) or its own part (the board's BMI088):
//   frames -> CanSimpleMotors / CanImu / OperatorLink -> SensorFrame + Command ->
//   ControlLoop::step -> trace telemetry -> Set_Input_Torque per driver -> decimated telemetry.
// The one tick every runner runs (board, PIL image, twip-fw): the platform owns time and
// wires parts. Free-running (real time), it calls drain() then step() on its own clock; in
// lockstep it calls wait_sync() and steps once per SYNC. A frame that fails to decode, or
// carries an id nobody here listens to, is counted and dropped.
//
// With a parameter server attached (serve_params), requests at the parameter protocol's id
// are answered on the bus (firmware/config/param_server.hpp): changes only while the last
// tick was STANDBY with the torque off. A committed set is applied at the start of the next
// tick: every component the parameter table configures (loop, drivers, encoder check,
// telemetry) is built again from it (with_settings), the loop starts over in BOOT (the IMU
// calibration runs again; those BOOT ticks count as STANDBY for the parameters) and the
// drivers are armed again, holding zero torque.
//
// The parameters are validated at construction. A configuration that fails never runs the
// control loop: every tick reports FAULT (kConfigInvalid) with config_error() naming the bad
// part, keeps the drivers idle, and can never arm.
//
//   static twip::app::FirmwareApp app{bus, twip::app::FirmwareAppParams{}};
//   app.start();                                  // arm the drivers (they hold zero torque)
//   while (running) { app.drain(); app.step(timing, overrun); }
//   app.stop();                                   // zero torque, drivers idle

#include <cstdint>
#include <memory>
#include <utility>

#include "firmware/app/can_imu.hpp"
#include "firmware/app/can_telemetry.hpp"
#include "firmware/app/cansimple_motors.hpp"
#include "firmware/app/encoder_monitor.hpp"
#include "firmware/app/imu_plausibility.hpp"
#include "firmware/app/operator_link.hpp"
#include "firmware/config/param_server.hpp"
#include "firmware/loop/command.hpp"
#include "firmware/loop/control_loop.hpp"
#include "firmware/protocol/can_id_map.hpp"
#include "firmware/protocol/nmt_frame.hpp"
#include "firmware/protocol/sync_frame.hpp"
#include "firmware/protocol/telemetry_frames.hpp"
#include "hal/can_bus.hpp"
#include "hal/loop_timing.hpp"

namespace twip::app {

struct FirmwareAppParams {
  ControlLoop::Params loop{};
  CanSimpleMotorsParams motors{};
  CanTelemetry::Params telemetry{};
  // Controller and reference the loop runs; the request and the remote speed and yaw rate
  // come from the operator link (drive-command frames), never from here.
  Command drive{};
  uint32_t max_frames_per_tick = 64;  // frames drain() takes per tick: a flood cannot stall the loop
  ImuPlausibility::Params imu_check{};     // stuck and jumping IMU samples are not used
  // The robot header the image was built with was refused (config::compiled_config's error:
  // "schema" or a field): validate() fails, so the drivers are never armed.
  const char* build_config_error = nullptr;
  float max_encoder_step_error_rad = 0.05f;  // rad, a wheel count off its velocity by more is a jump (EncoderMonitor)

  // nullptr, or the bad part: "build_config", "loop", "motors", "max_frames_per_tick", "drive",
  // "link", "imu_check", "encoder_check", "telemetry" ("motors" and "telemetry" also when
  // their dt_s is not the loop's).
  const char* validate() const;
  // 0 when valid, else the bad part's number in the status frame (1 loop, 2 motors,
  // 3 max_frames_per_tick, 4 drive, 5 link, 6 imu_check, 7 encoder_check, 8 build_config,
  // 9 telemetry).
  uint8_t config_error_code() const;
  // The operator link's timing: the loop's tick and its reference's remote timeout.
  OperatorLink::Params link() const { return {loop.dt_s, loop.reference.remote_timeout_s}; }
  EncoderMonitor::Params encoder_check() const {
    return {max_encoder_step_error_rad, loop.dt_s, loop.odometry.counts_per_rev};
  }
};

// `base` with every setting of the parameter table taken from `c` (firmware_app_params): what
// the table does not hold (the reference and its targets, the drivers' ODrive generation, the
// trace, the frame budget, the IMU and encoder checks) stays as `base` has it.
FirmwareAppParams with_settings(const FirmwareAppParams& base, const config::FirmwareConfig& c);
// The parameter table's settings of `app` read back: what a
// runner configured otherwise (twip-fw from a scenario) serves as its parameter defaults.
config::FirmwareConfig settings_of(const FirmwareAppParams& app);

struct FirmwareAppCounters {
  uint32_t ticks = 0;             // step() calls since start
  uint32_t malformed_frames = 0;  // a known id whose payload the decoder rejected
  uint32_t unknown_frames = 0;    // an id nobody here listens to
  uint32_t lost_sync_ticks = 0;   // SYNC numbers skipped (lockstep)
  uint32_t drain_limited = 0;     // ticks whose drain() stopped at max_frames_per_tick
  uint32_t repeated_syncs = 0;    // a SYNC of the same tick as the last one (duplicated): ignored
  uint32_t idle_resent = 0;       // FAULT sent idle again: a driver still reported closed loop
  uint32_t param_answers_lost = 0;  // parameter answers the bus refused to send
  uint32_t params_applied = 0;      // committed parameter sets the app was rebuilt from
  uint32_t params_not_applied = 0;  // committed sets whose derived Params failed validate() (not run)
};

enum class SyncWait : uint8_t {
  kSync = 0,      // a SYNC arrived; every frame before it has been taken
  kTimeout = 1,   // the bus stayed silent for the whole timeout
  kBusError = 2,  // the backend failed
  kStopped = 3,   // NMT Stop arrived: the time master ended the run
};

// Bus: the CAN driver (hal::CanBus, or a concrete bus for direct calls). Imu: a hal::Imu,
// constructed in place from imu_args; a CanImu also takes its frames from the bus.
template <typename Bus, typename Imu>
class FirmwareAppT {
 public:
  template <typename... ImuArgs>
  FirmwareAppT(Bus& bus, const FirmwareAppParams& params, ImuArgs&&... imu_args)
      : bus_(bus),
        params_(params),
        config_error_(params.validate()),
        config_error_code_(params.config_error_code()),
        loop_(params.loop),
        motors_(bus, params.motors),
        imu_(std::forward<ImuArgs>(imu_args)...),
        imu_check_(params.imu_check),
        encoder_check_(params.encoder_check()),
        link_(params.link()),
        telemetry_(bus, params.telemetry) {}

  // Torque control, passthrough input, closed loop, on both drivers (repeatable). The
  // drivers then hold zero torque until the loop balances.
  void start() {
    if (config_error_ == nullptr) motors_.arm();
  }
  // Answer the parameter protocol from `server` (statically allocated by the platform, booted
  // before this app was built from its booted() set, with_settings). Without one, its frames
  // count as unknown.
  void serve_params(config::ParamServer& server) { param_server_ = &server; }

  // The time master sent NMT Stop (to all nodes or ours): the run is over.
  bool stop_requested() const { return stop_requested_; }
  // Both drivers beat recently, without error, in closed loop (as of the last step()).
  bool drivers_closed_loop() const { return motors_.closed_loop(); }

  // Lockstep: takes frames until a SYNC; `timeout_us` bounds each silence, not the total.
  SyncWait wait_sync(uint32_t timeout_us, uint32_t& tick) {
    hal::CanFrame frame;
    for (;;) {
      switch (bus_.receive(frame, timeout_us)) {
        case hal::CanResult::kOk:
          if (route(frame, tick)) {
            // Lockstep: the ticks whose SYNC never came did not run, which is an overrun of
            // each of them (the supervisor's overrun_fault_ticks rule decides).
            overrun_pending_ += sync_gap_;
            encoder_check_.skip_ticks(sync_gap_);
            return SyncWait::kSync;
          }
          if (stop_requested_) return SyncWait::kStopped;
          break;
        case hal::CanResult::kTimeout:
          return SyncWait::kTimeout;
        default:
          return SyncWait::kBusError;
      }
    }
  }

  // Free-running: takes what has arrived, up to max_frames_per_tick.
  void drain() {
    hal::CanFrame frame;
    uint32_t tick = 0;
    for (uint32_t i = 0; i < params_.max_frames_per_tick; ++i) {
      if (bus_.receive(frame, 0) != hal::CanResult::kOk) return;
      route(frame, tick);  // free-running: a SYNC is only counted, the platform's clock rules
    }
    ++counters_.drain_limited;
  }

  // One control tick on what has been taken since the previous one. `timing` is the
  // previous tick's (telemetry); `overrun` is fed to the supervisor.
  ControlOutput step(const hal::LoopTiming& timing, bool overrun) {
    if (param_server_ != nullptr && in_standby_ && param_server_->unapplied() &&
        param_server_->revision() != refused_revision_) {
      apply_params();
    }
    silent_ticks_ = frames_since_step_ == 0 ? silent_ticks_ + 1u : 0u;
    frames_since_step_ = 0;
    SensorFrame frame;
    frame.imu = imu_check_.check(imu_.read());
    frame.wheel = motors_.collect();
    encoder_check_.check(frame.wheel);
    frame.overrun = overrun || overrun_pending_ > 0;
    if (overrun_pending_ > 0) --overrun_pending_;
    const Command command = link_.command(params_.drive);
    ControlOutput out;
    if (config_error_ == nullptr) {
      out = loop_.step(frame, command);
    } else {
      out.telemetry.mode = Mode::kFault;
      out.telemetry.fault = FaultCode::kConfigInvalid;
    }
    telemetry_.publish_trace(out);
    // Entering FAULT puts the drivers to idle (zero torque first); one torque frame per driver
    // either way, so a lockstep master counts exactly the tick's two.
    if (out.telemetry.mode == Mode::kFault && !fault_idled_) {
      motors_.idle();
      fault_idled_ = true;
      idle_beats_ = motors_.closed_loop_beats();
    } else if (out.telemetry.mode == Mode::kFault && motors_.closed_loop_beats() != idle_beats_) {
      // A driver still beats in closed loop: the idle request was lost (bus-off) or came
      // before it rebooted into closed loop. Ask again, once per such heartbeat.
      motors_.idle();
      idle_beats_ = motors_.closed_loop_beats();
      ++counters_.idle_resent;
    } else {
      motors_.write(out.actuator);
    }
    // Leaving FAULT (a reset): the idled drivers go back to closed loop, holding zero torque.
    if (out.telemetry.mode != Mode::kFault && fault_idled_) {
      motors_.arm();
      fault_idled_ = false;
    }
    // The BOOT ticks of a loop rebuilt from STANDBY by apply_params() count as STANDBY: the
    // host's next request (a save) need not wait for them.
    if (out.telemetry.mode != Mode::kBoot) restarting_ = false;
    in_standby_ = !out.actuator.enable &&
                  (out.telemetry.mode == Mode::kStandby || (restarting_ && out.telemetry.mode == Mode::kBoot));
    telemetry_.publish(counters_.ticks, out, timing);
    telemetry_.publish_status(counters_.ticks, status(out));
    ++counters_.ticks;
    return out;
  }

  // The parameters the app runs (those it was built with, or the last set it applied).
  const FirmwareAppParams& params() const { return params_; }

  // The configured part of the following ticks' Command (FirmwareAppParams::drive), for a
  // simulator's scripted yaw-rate target and oracle slope; the board keeps the one it started with.
  void set_drive(const Command& drive) { params_.drive = drive; }

  // Consecutive ticks before which no frame at all arrived (a silent bus: the peer is gone).
  uint32_t silent_ticks() const { return silent_ticks_; }

  // Zero torque, then both drivers to idle (also done once on entering FAULT).
  void stop() { motors_.idle(); }

  // nullptr, or the part of the parameters that failed validation at construction.
  const char* config_error() const { return config_error_; }
  const FirmwareAppCounters& counters() const { return counters_; }
  const CanSimpleMotors<Bus>& motors() const { return motors_; }
  const Imu& imu() const { return imu_; }
  const ImuPlausibility& imu_check() const { return imu_check_; }
  const EncoderMonitor& encoder_check() const { return encoder_check_; }
  Imu& imu() { return imu_; }
  const OperatorLink& link() const { return link_; }
  const ControlLoop& loop() const { return loop_; }
  uint32_t telemetry_failed_sends() const { return telemetry_.failed_sends(); }

  // The status frame's content for a tick's output (what step() publishes every telemetry period).
  protocol::TelemetryStatus status(const ControlOutput& out) const {
    protocol::TelemetryStatus s;
    const Telemetry& t = out.telemetry;
    s.heading_rad = t.heading_rad;
    s.yaw_rate_radps = t.yaw_rate_radps;
    s.yaw_rate_ref_radps = t.yaw_rate_ref_radps;
    s.disarming = t.disarming;
    s.tracking_hold = t.tracking_hold;
    s.arm_ready = t.arm_ready;
    s.link_fresh = link_.fresh();
    s.config_error = config_error_code_;
    if (param_server_ != nullptr) {
      s.config_source = static_cast<uint8_t>(param_server_->source());
      s.params_unapplied = param_server_->unapplied();
    }
    const OperatorLinkCounters& c = link_.counters();
    s.link.bad_checksum = c.bad_checksum;
    s.link.out_of_range = c.out_of_range;
    s.link.bad_format = c.bad_format;
    s.link.repeated_counter = c.repeated_counter;
    s.link.skipped_counter = c.skipped_counter;
    return s;
  }

 private:
  // The parameter server's running set, in place of the table's settings (STANDBY, torque
  // off). Not inlined: its Params stay off step()'s frame on the control path.
  [[gnu::noinline]] void apply_params() {
    const uint32_t revision = param_server_->revision();
    const FirmwareAppParams p = with_settings(params_, param_server_->running());
    if (p.validate() != nullptr) {
      refused_revision_ = revision;  // not retried every tick; the status keeps saying unapplied
      ++counters_.params_not_applied;
      return;
    }
    params_ = p;
    config_error_ = nullptr;
    config_error_code_ = 0;
    std::destroy_at(&loop_);
    std::construct_at(&loop_, params_.loop);
    std::destroy_at(&motors_);
    std::construct_at(&motors_, bus_, params_.motors);
    std::destroy_at(&encoder_check_);
    std::construct_at(&encoder_check_, params_.encoder_check());
    std::destroy_at(&telemetry_);
    std::construct_at(&telemetry_, bus_, params_.telemetry);
    motors_.arm();
    restarting_ = true;
    param_server_->applied(revision);
    ++counters_.params_applied;
  }

  // true for a SYNC (its tick in `tick`).
  bool route(const hal::CanFrame& frame, uint32_t& tick) {
    ++frames_since_step_;
    if (!frame.extended && frame.id == protocol::kNmtId) {
      const auto nmt = protocol::decode_nmt(frame);
      if (!nmt.ok()) {
        ++counters_.malformed_frames;
      } else if (nmt.value.command == protocol::NmtCommand::kStop) {
        stop_requested_ = true;  // any node id: the drivers stop too, so the loop cannot run on
      }
      return false;
    }
    if (!frame.extended && frame.id == protocol::kSyncId) {
      const auto sync = protocol::decode_sync(frame);
      if (!sync.ok()) {
        ++counters_.malformed_frames;
        return false;
      }
      sync_gap_ = 0;
      if (sync_seen_) {
        const auto ahead = static_cast<int32_t>(sync.value.tick - last_sync_);
        if (ahead == 0) {
          ++counters_.repeated_syncs;  // a duplicate: never a second tick for one SYNC
          return false;
        }
        // A step back is the time master restarting: the platform decides (twip-fw stops).
        if (ahead > 0) sync_gap_ = static_cast<uint32_t>(ahead) - 1u;
        counters_.lost_sync_ticks += sync_gap_;
      }
      sync_seen_ = true;
      last_sync_ = sync.value.tick;
      tick = sync.value.tick;
      return true;
    }
    if (!frame.extended && frame.id == protocol::kParamRequestId && param_server_ != nullptr) {
      hal::CanFrame answer;
      if (param_server_->handle(frame, in_standby_, answer) && bus_.send(answer) != hal::CanResult::kOk)
        ++counters_.param_answers_lost;
      return false;
    }
    if (!frame.extended && frame.id == protocol::kDriveCommandId) {
      link_.accept(frame);  // OperatorLink counts its own rejections
      return false;
    }
    if constexpr (requires { imu_.accept(frame); }) {
      if (imu_.accept(frame)) return false;  // CanImu counts its own malformed frames
    }
    switch (motors_.accept(frame)) {
      case FrameUse::kTaken:
      case FrameUse::kMalformed:  // counted by CanSimpleMotors
        break;
      case FrameUse::kNotOurs:
        ++counters_.unknown_frames;
        break;
    }
    return false;
  }

  Bus& bus_;
  FirmwareAppParams params_;
  const char* config_error_;
  uint8_t config_error_code_;
  ControlLoop loop_;
  CanSimpleMotors<Bus> motors_;
  Imu imu_;
  ImuPlausibility imu_check_;
  EncoderMonitor encoder_check_;
  OperatorLink link_;
  CanTelemetryT<Bus> telemetry_;
  FirmwareAppCounters counters_{};
  uint32_t last_sync_ = 0;
  bool sync_seen_ = false;
  bool stop_requested_ = false;
  bool fault_idled_ = false;
  uint32_t idle_beats_ = 0;       // closed_loop_beats() when the drivers were last idled
  uint32_t sync_gap_ = 0;         // SYNC ticks skipped before the last SYNC
  uint32_t overrun_pending_ = 0;  // skipped ticks still to report as overruns
  uint32_t frames_since_step_ = 0;
  uint32_t silent_ticks_ = 0;
  config::ParamServer* param_server_ = nullptr;
  bool in_standby_ = false;  // the last tick was STANDBY with the torque off: parameters may change
  bool restarting_ = false;  // the loop is in the BOOT ticks after apply_params()
  uint32_t refused_revision_ = UINT32_MAX;  // a parameter revision whose Params failed validate()
};

// The app on a bus that carries the IMU too (twip-fw, the PIL image).
using FirmwareApp = FirmwareAppT<hal::CanBus, CanImu>;

}  // namespace twip::app
