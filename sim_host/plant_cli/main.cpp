// twip-plant: the plant simulator (sim_host) as the robot's bus: two emulated ODrive drivers
// and the IMU on a CAN bus, the scenario's plant behind them, the run log of DESIGN.md
// section 5. In lockstep it is the time master (sim_host/bus/bus_run.hpp). Usage in
// plant_args.cpp.

#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "firmware/protocol/can_id_map.hpp"
#include "platform/linux/can_bus_url.hpp"
#include "platform/linux/candump_log.hpp"
#include "platform/linux/cli_main.hpp"
#include "platform/linux/rt_clock.hpp"
#include "platform/linux/udp_can_bus.hpp"
#include "sim_host/bus/bus_run.hpp"
#include "sim_host/plant_cli/plant_args.hpp"
#include "sim_host/scenario/scenario_loader.hpp"

namespace {

using namespace twip;
using namespace twip::platform;
using twip::sim::PlantArgs;
using twip::sim::PlantUsageError;


// Not a cannelloni datagram: wrong version byte, short, arbitrary payload.
constexpr uint8_t kGarbage[] = {0x7E, 0x00, 0xFF, 0x13, 0x37};

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

int run(const PlantArgs& a) {
  sim::Scenario s = sim::load_scenario(a.scenario_file);
  if (a.seed) s.run.seed = *a.seed;
  if (a.duration_s) s.run.duration_s = *a.duration_s;

  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  std::unique_ptr<CanBackend> bus = open_can_bus(a.bus);
  auto* udp = dynamic_cast<UdpCanBus*>(bus.get());
  uint64_t sim_time_us = 0;
  CandumpTap* tap = nullptr;
  if (!a.candump_file.empty()) {
    CandumpTap::TimeSource clock = wall_clock_us;
    if (a.lockstep) clock = [base = lockstep_epoch_base_us(), &sim_time_us] { return base + sim_time_us; };
    auto t = std::make_unique<CandumpTap>(std::move(bus), std::make_unique<CandumpWriter>(a.candump_file, "twip"), clock);
    tap = t.get();
    bus = std::move(t);
  }
  std::unique_ptr<CanBackend> operator_bus;
  if (!a.operator_bus.empty()) operator_bus = open_can_bus(a.operator_bus);
  auto* operator_udp = dynamic_cast<UdpCanBus*>(operator_bus.get());
  // First line on stdout: where the firmware must point its --bus peer (port 0 = chosen now),
  // then where the operator's remote must send.
  std::printf("twip-plant: bus %s%s%s%s%s\n", bus->describe().c_str(),
              udp ? (" port " + std::to_string(udp->local_port())).c_str() : "",
              operator_bus ? "; operator " : "", operator_bus ? operator_bus->describe().c_str() : "",
              operator_udp ? (" operator port " + std::to_string(operator_udp->local_port())).c_str() : "");
  std::fflush(stdout);

  std::optional<sim::RunLog> log;
  if (!a.log_file.empty()) log.emplace(a.log_file);

  sim::BusRunOptions opt;
  opt.faults = a.faults;
  opt.odrive = a.odrive;
  opt.fault_at_s = a.fault_at_s;
  opt.firmware_timeout_us = a.timeout_ms * 1000u;
  opt.start_timeout_us = a.start_timeout_ms * 1000u;
  const uint64_t tick_us = static_cast<uint64_t>(s.plant.tick_s * 1e6 + 0.5);
  opt.play_timeline = a.play_timeline;
  MonotonicClock pace_clock;
  std::optional<RtTicker> pace_ticker;
  if (a.pace) pace_ticker.emplace(static_cast<uint32_t>(s.plant.tick_s * 1e9 + 0.5), pace_clock);
  uint64_t operator_frames = 0;
  if (operator_bus) {
    // The firmware's telemetry back to the operator (the trace's position for the speed), and
    // its parameter answers (twip-param on the operator's link).
    opt.tap = [&](const hal::CanFrame& f) {
      const bool telemetry = !f.extended && ((f.id >= protocol::kTelemetryStateId && f.id <= protocol::kTelemetryTimingId) ||
                                             f.id == protocol::kTracePositionId || f.id == protocol::kTelemetryStatusId ||
                                             f.id == protocol::kTelemetryLinkId || f.id == protocol::kParamResponseId);
      if (telemetry) operator_bus->send(f);
    };
  }
  opt.on_tick = [&](uint32_t tick, bool faults_active) {
    if (g_stop) throw std::runtime_error("stopped by signal");
    if (pace_ticker) {
      bool overran = false;
      pace_ticker->wait_next(overran);
    }
    if (operator_bus) {
      hal::CanFrame f;
      while (operator_bus->receive(f, 0) == hal::CanResult::kOk) {
        bus->send(f);  // as received: the firmware judges it
        ++operator_frames;
      }
    }
    sim_time_us = tick * tick_us;
    if (udp && faults_active && a.faults.garbage_every_ticks > 0 && tick % a.faults.garbage_every_ticks == 0)
      udp->send_raw_datagram(kGarbage, sizeof kGarbage);
  };
  MonotonicClock clock;
  std::optional<RealtimeProcess> realtime;
  std::optional<RtTicker> ticker;
  if (!a.lockstep) {
    realtime.emplace(a.priority);
    if (!realtime->warning().empty()) std::cerr << "twip-plant: warning: " << realtime->warning() << "\n";
    ticker.emplace(static_cast<uint32_t>(s.plant.tick_s * 1e9 + 0.5), clock);
    opt.pace = [&] {
      bool overran = false;
      ticker->wait_next(overran);
    };
  }

  int code = kExitOk;
  try {
    const sim::BusRunResult r = sim::run_on_bus(s, *bus, opt, log ? &*log : nullptr);
    const auto& b = r.bus;
    std::printf("twip-plant: %s: %d ticks after %d held, %s at t = %.3f s; bus: sensor frames dropped %llu, torque "
                "frames dropped %llu, malformed %llu, unknown %llu; firmware %s\n",
                s.name.c_str(), r.run.ticks, r.run.held_ticks, r.run.fell ? "fell" : "no fall", r.run.end_time_s,
                static_cast<unsigned long long>(b.sensor_dropped), static_cast<unsigned long long>(b.torque_dropped),
                static_cast<unsigned long long>(b.malformed_frames), static_cast<unsigned long long>(b.unknown_frames),
                r.firmware_idled ? "idled the drivers" : "did NOT idle the drivers");
    if (!s.faults.empty())
      std::printf("twip-plant: faults: %zu scheduled; %llu frames kept off the bus or ignored, %llu added, %llu "
                  "encoder count wraps\n",
                  s.faults.size(), static_cast<unsigned long long>(b.fault_dropped),
                  static_cast<unsigned long long>(b.fault_extra), static_cast<unsigned long long>(b.encoder_wraps));
    if (operator_bus) std::printf("twip-plant: relayed %llu operator frames\n", static_cast<unsigned long long>(operator_frames));
  } catch (const sim::FirmwareLost& e) {
    std::cerr << "twip-plant: " << e.what() << "\n";
    code = kExitPeerLost;
  } catch (const std::runtime_error& e) {
    if (!g_stop) throw;
    std::printf("twip-plant: stopped by signal\n");
  }
  if (log) log->close();
  if (tap) tap->flush();
  std::fflush(stdout);
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  return twip::platform::run_cli<PlantUsageError>("twip-plant", [&] {
    const PlantArgs a = twip::sim::parse_plant_args(std::vector<std::string>(argv + 1, argv + argc));
    if (a.help) {
      std::cout << twip::sim::plant_usage();
      return twip::platform::kExitOk;
    }
    return run(a);
  });
}
