// twip-fw: the firmware (firmware/app FirmwareApp over ControlLoop) as a Linux process on a
// CAN bus. Real time: its own CLOCK_MONOTONIC tick (rt_clock.hpp). Lockstep: one tick per
// SYNC of the time master (twip-plant). Usage in fw_args.cpp.

#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "firmware/app/firmware_app.hpp"
#include "firmware/config/firmware_config.hpp"
#include "firmware/config/param_server.hpp"
#include "firmware/config/param_table.hpp"
#include "platform/linux/can_bus_url.hpp"
#include "platform/linux/cli_main.hpp"
#include "platform/linux/candump_log.hpp"
#include "platform/linux/file_flash_sectors.hpp"
#include "platform/linux/fw_args.hpp"
#include "platform/linux/fw_log.hpp"
#include "platform/linux/rt_clock.hpp"
#include "sim_host/report/run_log.hpp"
#include "sim_host/scenario/robot_file.hpp"
#include "sim_host/scenario/scenario_loader.hpp"
#include "sim_host/sil/firmware_in_the_loop.hpp"

namespace {

// The field a rejection names, one level further where the failing part says which: "loop"
// becomes "loop.slope.window_s", "telemetry" "telemetry.period_s".
std::string rejected_field(const twip::app::FirmwareAppParams& p, const char* bad) {
  std::string what = bad;
  const char* inner = nullptr;
  if (what == "loop") {
    const char* part = p.loop.validate();
    if (part == nullptr) return what;
    what += std::string(".") + part;
    if (std::string(part) == "slope") inner = p.loop.slope.validate(p.loop.robot);
    if (std::string(part) == "supervisor") inner = p.loop.supervisor.validate();
  } else if (what == "motors") {
    inner = p.motors.validate();
  } else if (what == "telemetry") {
    inner = p.telemetry.validate();
  }
  if (inner != nullptr) what += std::string(".") + inner;
  return what;
}

using namespace twip;
using namespace twip::platform;

constexpr uint32_t kWaitChunkUs = 100000;     // lockstep: signal checks at least every 100 ms
constexpr uint32_t kPeerTimeoutUs = 1000000;  // silence that means the peer is gone
constexpr uint32_t kStartTimeoutUs = 10000000;

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

void install_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;  // no SA_RESTART: a blocking wait returns to check the flag
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

struct Config {
  config::FirmwareConfig settings{};  // what `app` was derived from: the parameter defaults
  app::FirmwareAppParams app{};  // app.drive: controller and reference; the operator arms over the bus
  double tick_s = 0.001;
};

Config configure(const FwArgs& a) {
  Config c;
  const float dt = 1.0f / static_cast<float>(a.rate_hz);
  c.tick_s = 1.0 / a.rate_hz;
  config::FirmwareConfig fc;  // the compiled-in defaults: robots/wip-bot.toml
  if (!a.robot_file.empty()) fc = sim::load_robot_file(a.robot_file).config;
  ControllerKind kind = a.controller.value_or(fc.controller);
  Command drive;
  drive.reference = ReferenceMode::kVelocity;
  if (!a.scenario_file.empty()) {
    const sim::Scenario s = sim::load_scenario(a.scenario_file);
    if (!a.controller && !s.controller)
      throw FwUsageError(a.scenario_file + ": controller 'none' is not firmware; pass --controller");
    if (!a.controller) kind = *s.controller;
    if (a.lockstep && std::abs(s.plant.tick_s - c.tick_s) > 1e-12)
      throw FwUsageError("--rate " + std::to_string(a.rate_hz) + " differs from the scenario's tick of " +
                         std::to_string(s.plant.tick_s) + " s");
    if (s.reference.yaw_rate_from_s > 0.0)
      throw FwUsageError(a.scenario_file + ": reference.yaw_rate_from is a time line twip-fw cannot follow "
                         "(it runs one constant command); run the scenario with twip-sim");
    const auto p = sim::FirmwareInTheLoop::Params::for_scenario(s, kind);
    fc = p.config;
    drive = p.command;
  }
  c.settings = fc;
  c.app = config::firmware_app_params(fc, dt);  // every duration in ticks of this rate
  c.app.drive = drive;
  if (a.speed_mps) c.app.drive.target_speed_mps = static_cast<float>(*a.speed_mps);
  c.app.drive.controller = kind;
  if (a.odrive) {  // the flag wins over the configuration's motor.odrive
    c.settings.odrive = *a.odrive;
    c.app.motors.generation = *a.odrive;
  }
  c.app.telemetry.trace = a.trace;
  if (const char* bad = c.app.validate())
    throw FwUsageError("firmware configuration rejected at --rate " + std::to_string(a.rate_hz) +
                       " Hz: " + rejected_field(c.app, bad));
  return c;
}

struct Outcome {
  int code = kExitOk;
  std::string why = "done";
};

void report(const app::FirmwareApp& app, const hal::CanBus& bus, const Outcome& o, Mode mode, FaultCode fault) {
  const auto& c = app.counters();
  std::printf("twip-fw: %s after %u ticks; mode %s fault %u; frames dropped: malformed %u (motors %u, imu %u) "
              "unknown %u, bus rx dropped %u; lost sync ticks %u\n",
              o.why.c_str(), c.ticks, twip::sim::mode_name(mode), static_cast<unsigned>(fault),
              c.malformed_frames + app.motors().malformed_frames() + app.imu().malformed_frames(),
              app.motors().malformed_frames(), app.imu().malformed_frames(), c.unknown_frames,
              bus.error_status().rx_dropped, c.lost_sync_ticks);
  const auto& l = app.link().counters();
  std::printf("twip-fw: operator link: applied %u; rejected: bad checksum %u, out of range %u, bad format %u, "
              "repeated counter %u, skipped counter %u\n",
              l.applied, l.bad_checksum, l.out_of_range, l.bad_format, l.repeated_counter, l.skipped_counter);
}

// A driver whose heartbeat does not fit the configured ODrive generation is never driven:
// the run ends at start-up with one line naming the driver and the bytes it sent.
std::string driver_refusal(const app::FirmwareApp& app) {
  namespace od = protocol::odrive;
  const auto& motors = app.motors();
  for (size_t w = 0; w < kWheelCount; ++w) {
    const auto& r = motors.layout_refused(w);
    if (!r.refused) continue;
    const hal::CanFrame& f = r.frame;
    const od::Generation other = motors.generation() == od::Generation::k05 ? od::Generation::k06 : od::Generation::k05;
    char what[96];
    if (r.by_version) {
      std::snprintf(what, sizeof what, "answered Get_Version with firmware %u.%u.%u", f.data[4], f.data[5], f.data[6]);
    } else {
      std::snprintf(what, sizeof what, "sent a heartbeat that is not ODrive %s's layout (bytes 4-7: %02X %02X %02X %02X)",
                    od::generation_name(motors.generation()), f.data[4], f.data[5], f.data[6], f.data[7]);
    }
    return std::string("refusing to drive: the ") + (w == kLeftWheel ? "left" : "right") + " driver (node " +
           std::to_string(od::node_of(f.id)) + ") " + what + ", but --odrive is " +
           od::generation_name(motors.generation()) + "; if it runs firmware " + od::generation_name(other) +
           ".x pass --odrive " + od::generation_name(other);
  }
  return {};
}

const char* source_name(config::StoreSource s) {
  switch (s) {
    case config::StoreSource::kSectorA: return "sector A";
    case config::StoreSource::kSectorB: return "sector B";
    case config::StoreSource::kDefaults: break;
  }
  return "defaults";
}

int run(const FwArgs& a) {
  Config cfg = configure(a);
  std::optional<FileFlashSectors> flash;
  std::optional<config::ParamServer> params;
  if (!a.param_file.empty()) {
    // The table's settings of what runs without a stored copy: the server's defaults (reset).
    config::FirmwareConfig base = cfg.settings;
    base.controller = cfg.app.drive.controller;  // --controller or the scenario's
    if (const char* bad = config::validate(base))
      throw FwUsageError(std::string("the scenario's settings fail the parameter table's check at ") + bad);
    flash.emplace(a.param_file);
    params.emplace(*flash, base);
    const config::StoreSource source = params->boot();
    if (params->stored_rejected())
      std::cerr << "twip-fw: warning: " << a.param_file << ": the stored parameters fail their check; running the defaults\n";
    if (source != config::StoreSource::kDefaults) {
      const ControllerKind asked = cfg.app.drive.controller;
      cfg.app = app::with_settings(cfg.app, params->booted());
      if (a.controller && cfg.app.drive.controller != asked) {
        const config::ParamField& kind = *config::find_field("controller.kind");
        std::string_view stored, given;
        config::choice_name(kind, kind.get(params->booted()), stored);
        config::choice_name(kind, static_cast<float>(static_cast<uint8_t>(asked)), given);
        std::cerr << "twip-fw: warning: " << a.param_file << " holds controller.kind " << stored
                  << ", which replaces --controller " << given << "\n";
      }
      if (const char* bad = cfg.app.validate())
        throw FwUsageError(a.param_file + ": the stored parameters give a rejected firmware configuration: " + bad);
    }
    std::cerr << "twip-fw: parameters: " << source_name(source) << " of " << a.param_file << "\n";
  }
  install_signals();

  uint64_t sim_time_us = 0;  // lockstep candump clock: the SYNC tick's simulated time
  std::unique_ptr<CanBackend> bus = open_can_bus(a.bus);
  CandumpTap* tap = nullptr;
  if (!a.candump_file.empty()) {
    auto writer = std::make_unique<CandumpWriter>(
        a.candump_file, "twip", a.lockstep ? AsyncFileSink::WhenBehind::kWait : AsyncFileSink::WhenBehind::kDrop);
    CandumpTap::TimeSource clock = wall_clock_us;
    if (a.lockstep) clock = [base = lockstep_epoch_base_us(), &sim_time_us] { return base + sim_time_us; };
    auto t = std::make_unique<CandumpTap>(std::move(bus), std::move(writer), clock);
    tap = t.get();
    bus = std::move(t);
  }
  const uint64_t max_ticks = a.duration_s ? static_cast<uint64_t>(*a.duration_s * a.rate_hz + 0.5) : UINT64_MAX;
  std::optional<FwLog> log;
  if (!a.log_file.empty())
    log.emplace(a.log_file, a.lockstep ? AsyncFileSink::WhenBehind::kWait : AsyncFileSink::WhenBehind::kDrop);

  auto app = std::make_unique<app::FirmwareApp>(*bus, cfg.app);
  if (params) app->serve_params(*params);
  Outcome outcome;
  ControlOutput out;
  hal::LoopTiming timing;
  const uint64_t tick_us = static_cast<uint64_t>(cfg.tick_s * 1e6 + 0.5);

  app->start();
  if (a.lockstep) {
    std::cerr << "twip-fw: lockstep on " << bus->describe() << "\n";
    uint32_t tick = 0;
    uint32_t silent_us = 0;
    bool first = true;
    uint32_t last_tick = 0;
    for (uint64_t n = 0; n < max_ticks;) {
      if (g_stop) {
        outcome.why = "stopped by signal";
        break;
      }
      const app::SyncWait w = app->wait_sync(kWaitChunkUs, tick);
      if (w == app::SyncWait::kStopped) {
        outcome.why = "stopped by the time master (NMT Stop)";
        break;
      }
      if (w == app::SyncWait::kBusError) {
        outcome = {kExitPeerLost, "bus error"};
        std::cerr << "twip-fw: the bus failed (" << bus->describe() << ")\n";
        break;
      }
      if (w == app::SyncWait::kTimeout) {
        silent_us += kWaitChunkUs;
        if (first && silent_us < kStartTimeoutUs) {
          app->start();  // the time master may not have been listening yet
          continue;
        }
        if (!first && silent_us < kPeerTimeoutUs) continue;
        outcome = {kExitPeerLost, "lost the time master"};
        std::cerr << "twip-fw: lost the time master: no SYNC within " << silent_us / 1000 << " ms"
                  << (first ? " of start" : " after tick " + std::to_string(last_tick)) << "\n";
        break;
      }
      silent_us = 0;
      if (!first && tick <= last_tick) {
        outcome = {kExitPeerLost, "time master restarted"};
        std::cerr << "twip-fw: the time master restarted (SYNC went from " << last_tick << " to " << tick << ")\n";
        break;
      }
      first = false;
      last_tick = tick;
      sim_time_us = static_cast<uint64_t>(tick) * tick_us;
      out = app->step(timing, false);
      if (log) log->append(tick, out, timing);
      ++n;
      if (const std::string why = driver_refusal(*app); !why.empty()) {
        outcome = {kExitBadInput, "refused the drivers"};
        std::cerr << "twip-fw: " << why << "\n";
        break;
      }
    }
  } else {
    const RealtimeProcess realtime(a.priority);
    if (!realtime.warning().empty()) std::cerr << "twip-fw: warning: " << realtime.warning() << "\n";
    std::cerr << "twip-fw: real time at " << a.rate_hz << " Hz on " << bus->describe() << "\n";
    MonotonicClock clock;
    RtTicker ticker(static_cast<uint32_t>(1000000000u / a.rate_hz), clock);
    bool armed_once = false;
    for (uint64_t n = 0; n < max_ticks; ++n) {
      bool overran = false;
      timing = ticker.wait_next(overran);
      if (g_stop) {
        outcome.why = "stopped by signal";
        break;
      }
      app->drain();
      out = app->step(timing, overran);
      if (log) log->append(app->counters().ticks - 1u, out, timing);
      armed_once = armed_once || app->drivers_closed_loop();
      // Until the drivers first answer in closed loop, arm again every 100 ms.
      if (!armed_once && n % (a.rate_hz / 10) == 0) app->start();
      ticker.end_of_work();
      if (const std::string why = driver_refusal(*app); !why.empty()) {
        outcome = {kExitBadInput, "refused the drivers"};
        std::cerr << "twip-fw: " << why << "\n";
        break;
      }
      if (app->stop_requested()) {
        outcome.why = "stopped by NMT Stop";
        break;
      }
      if (app->silent_ticks() >= a.rate_hz) {
        outcome = {kExitPeerLost, "lost the bus peer"};
        std::cerr << "twip-fw: lost the plant / drivers: no frame for 1 s\n";
        break;
      }
    }
    std::printf("twip-fw: timing: ticks %llu period_us %u wake_latency_us %s; compute_us %s; overruns %u "
                "(late wake-ups %u, late finishes %u, ticks skipped %llu)\n",
                static_cast<unsigned long long>(ticker.ticks()), 1000000u / a.rate_hz,
                ticker.wake_latency().summary().c_str(), ticker.compute().summary().c_str(), ticker.overruns(),
                ticker.late_wakeups(), ticker.late_finishes(), static_cast<unsigned long long>(ticker.skipped_ticks()));
  }
  app->stop();
  if (tap) {
    tap->flush();
    if (tap->dropped_lines() > 0)
      std::cerr << "twip-fw: warning: " << a.candump_file << ": " << tap->dropped_lines()
                << " frames not logged (the disk fell behind the loop)\n";
  }
  if (log) {
    log->close();
    if (log->dropped_rows() > 0)
      std::cerr << "twip-fw: warning: " << a.log_file << ": " << log->dropped_rows()
                << " rows dropped (the disk fell behind the loop)\n";
    if (log->write_failed()) std::cerr << "twip-fw: warning: " << a.log_file << ": writing failed (disk full?)\n";
  }
  report(*app, *bus, outcome, out.telemetry.mode, out.telemetry.fault);
  if (params) {
    const auto& pc = params->counters();
    std::printf("twip-fw: parameters: answered %u, refused %u, malformed %u; sets applied %u, not applied %u\n",
                pc.answered, pc.refused, pc.malformed, app->counters().params_applied, app->counters().params_not_applied);
    if (!flash->last_error().empty()) std::cerr << "twip-fw: warning: " << flash->last_error() << "\n";
  }
  std::fflush(stdout);
  return outcome.code;
}

}  // namespace

int main(int argc, char** argv) {
  return twip::platform::run_cli<FwUsageError>("twip-fw", [&] {
    const FwArgs a = parse_fw_args(std::vector<std::string>(argv + 1, argv + argc));
    if (a.help) {
      std::cout << fw_usage();
      return twip::platform::kExitOk;
    }
    return run(a);
  });
}
