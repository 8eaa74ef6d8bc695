// Scheduled bus faults ([[fault]], README "Faults") against the firmware in process: the
// plant's bus node (the one twip-plant uses in lockstep) injects each kind, and the test
// checks the documented reaction: the robot keeps balancing through what the firmware can
// bridge, otherwise FAULT with zero torque at the drivers and both axes idle within one
// tick of the fault being detected.
#include <doctest/doctest.h>

#include <string>

#include "sim_host/bus/fault_campaign.hpp"
#include "sim_host/scenario/scenario_error.hpp"
#include "sim_host/scenario/scenario_loader.hpp"
#include "sim_host/sil/firmware_in_the_loop.hpp"
#include "sim_host/sil/scenario_run.hpp"

using namespace twip;
using namespace twip::sim;

namespace {

// Flat ground, LQR, a slow drive; faults count from the release (whenever arming happens).
std::string scenario_text(const std::string& faults, double duration_s = 5.0) {
  return R"([terrain]
kind = "flat"
[initial]
x = 0
theta_b = 0.05
[reference]
speed = 0.2
[controller]
kind = "lqr"
[run]
duration = )" + std::to_string(duration_s) +
         R"(
seed = 7
)" + faults;
}

struct FaultRun {
  RunResult result;
  int release_tick = -1;       // first tick the firmware reported BALANCE
  int fault_tick = -1;         // first tick the firmware reported FAULT
  FaultCode fault = FaultCode::kNone;
  int fault_enabled_ticks = 0;  // ticks from the fault on whose firmware output enabled torque
  int stopped_tick = -1;        // first tick from which on the drivers apply zero torque, both idle
  PlantBusCounters bus{};
  app::FirmwareAppCounters fw{};
  uint32_t imu_old = 0, imu_unpaired = 0, imu_stuck = 0, imu_jumps = 0, encoder_jumps = 0;
};

FaultRun run_with(const std::string& faults, double duration_s = 5.0) {
  const Scenario s = parse_scenario(scenario_text(faults, duration_s), "fault.toml");
  FirmwareInTheLoop fw{s, FirmwareInTheLoop::Params::for_scenario(s, ControllerKind::kLqr)};
  FaultRun r;
  int k = 0;
  r.result = run_scenario(s, [&](const SensorFrame& f, double t, const PlantState& x, const PlantKinematics& kin) {
    const TickDecision d = fw.step(f, t, x, kin);
    const Telemetry& tel = fw.output().telemetry;
    if (r.release_tick < 0 && tel.mode == Mode::kBalance) r.release_tick = k;
    if (r.fault_tick < 0 && tel.mode == Mode::kFault) {
      r.fault_tick = k;
      r.fault = tel.fault;
    }
    if (r.fault_tick >= 0 && fw.output().actuator.enable) ++r.fault_enabled_ticks;
    const auto applied = fw.node().motor_torque_nm();
    const bool stopped = applied[0] == 0.0f && applied[1] == 0.0f && fw.node().all_idle();
    if (r.fault_tick >= 0 && stopped && r.stopped_tick < 0) r.stopped_tick = k;
    if (!stopped) r.stopped_tick = -1;
    ++k;
    return d;
  }, nullptr);
  r.bus = fw.node().counters();
  r.fw = fw.firmware_counters();
  r.imu_old = fw.app().imu().old_samples();
  r.imu_stuck = fw.app().imu_check().stuck_samples();
  r.imu_unpaired = fw.app().imu().unpaired_frames();
  r.imu_jumps = fw.app().imu_check().jump_samples();
  r.encoder_jumps = fw.app().encoder_check().jumps();
  return r;
}

std::string fault(const std::string& kind, double time_s, double duration_s, const std::string& extra = "") {
  return "[[fault]]\nkind = \"" + kind + "\"\ntime = " + std::to_string(time_s) + "\nduration = " +
         std::to_string(duration_s) + "\n" + extra;
}

void check_kept_balancing(const FaultRun& r) {
  CHECK(r.release_tick >= 0);
  CHECK(r.fault_tick == -1);
  CHECK_FALSE(r.result.fell);
  CHECK_FALSE(r.result.failure.ran_away);
  CHECK_FALSE(r.result.failure.left_ground);
  CHECK(r.result.end_time_s == doctest::Approx(5.0));
}

// FAULT with `code`, zero torque from the firmware from that tick on, and the drivers at
// zero torque, idle, within `stop_within` ticks of it (one, unless the bus cannot carry it).
void check_faulted(const FaultRun& r, FaultCode code, int earliest_tick, int latest_tick, int stop_within = 1) {
  REQUIRE(r.fault_tick >= 0);
  CHECK(static_cast<int>(r.fault) == static_cast<int>(code));
  CHECK(r.fault_tick >= earliest_tick);
  CHECK(r.fault_tick <= latest_tick);
  CHECK(r.fault_enabled_ticks == 0);
  REQUIRE(r.stopped_tick >= 0);
  CHECK(r.stopped_tick - r.fault_tick <= stop_within);
}

constexpr double kAt = 1.0;     // s after release
constexpr int kAtTicks = 1000;  // the same in ticks

}  // namespace

TEST_CASE("GIVEN no [[fault]] WHEN the reference run goes THEN it balances and the bus node adds or drops nothing") {
  const FaultRun r = run_with("");
  check_kept_balancing(r);
  CHECK(r.bus.fault_dropped == 0);
  CHECK(r.bus.fault_extra == 0);
  CHECK(r.fw.lost_sync_ticks == 0);
}

TEST_CASE("GIVEN IMU frames lost in bursts WHEN a burst is shorter than the staleness limit THEN it keeps balancing; WHEN longer THEN FAULT kImuStale") {
  const FaultRun short_burst = run_with(fault("imu_loss", kAt, 0.004));
  check_kept_balancing(short_burst);
  CHECK(short_burst.bus.sensor_dropped == 8);  // 4 ticks x (gyro, accel)
  // AND 10 % of the frames lost at random for 0.3 s (19 % of the samples): never 6 in a row
  const FaultRun some = run_with(fault("imu_loss", kAt, 0.3, "loss = 0.1\n"));
  check_kept_balancing(some);
  CHECK(some.bus.sensor_dropped > 30);
  // AND 30 % lost (51 % of the samples): 6 in a row happen within 0.3 s, which is a FAULT
  const FaultRun many = run_with(fault("imu_loss", kAt, 0.3, "loss = 0.3\n"));
  check_faulted(many, FaultCode::kImuStale, many.release_tick + kAtTicks + 5, many.release_tick + kAtTicks + 300);
  const FaultRun long_burst = run_with(fault("imu_loss", kAt, 0.05));
  // THEN the sixth tick without a sample faults (max_stale_s 5 ms: 5 ticks)
  check_faulted(long_burst, FaultCode::kImuStale, long_burst.release_tick + kAtTicks + 5,
                long_burst.release_tick + kAtTicks + 6);
}

TEST_CASE("GIVEN the IMU stuck on its last sample WHEN briefly THEN it keeps balancing; WHEN for 50 ms THEN its samples are not used and FAULT kImuStale follows") {
  const FaultRun brief = run_with(fault("imu_stuck", kAt, 0.002));
  check_kept_balancing(brief);
  CHECK(brief.imu_stuck == 0);  // two repeats are still used
  const FaultRun stuck = run_with(fault("imu_stuck", kAt, 0.05));
  CHECK(stuck.imu_stuck >= 6);
  // THEN from the third repeat on no sample is fresh; the sixth of those faults
  check_faulted(stuck, FaultCode::kImuStale, stuck.release_tick + kAtTicks + 8, stuck.release_tick + kAtTicks + 9);
}

TEST_CASE("GIVEN the IMU's pitch rate jumping by 10 rad/s WHEN for 3 ms THEN the samples are not used and it keeps balancing; WHEN for 50 ms THEN FAULT kImuStale") {
  const FaultRun brief = run_with(fault("imu_jump", kAt, 0.003, "gyro = 10\n"));
  check_kept_balancing(brief);
  CHECK(brief.imu_jumps == 3);
  const FaultRun held = run_with(fault("imu_jump", kAt, 0.05, "gyro = 10\naccel = -20\n"));
  check_faulted(held, FaultCode::kImuStale, held.release_tick + kAtTicks + 5, held.release_tick + kAtTicks + 6);
}

TEST_CASE("GIVEN the pitch gyro offset by 0.7 rad/s for 0.276 s (campaign seed 3, run 5) WHEN it steps in THEN its samples are not used and FAULT kImuStale follows, not a run-away") {
  // Below the former 1.0 rad/s step limit this offset tilted the estimate by 0.19 rad and the
  // robot ran away without a FAULT; no ground of the study steps the pitch rate by more than
  // 0.155 rad/s in a tick (ImuPlausibility::Params::max_gyro_step_radps = 0.5).
  const FaultRun offset = run_with(fault("imu_jump", kAt, 0.276, "gyro = 0.7\naccel = 0.0\n"));
  check_faulted(offset, FaultCode::kImuStale, offset.release_tick + kAtTicks + 5, offset.release_tick + kAtTicks + 6);
  // AND a 0.3 rad/s offset (within the limit) is left to the attitude estimator: it keeps balancing
  const FaultRun small = run_with(fault("imu_jump", kAt, 0.276, "gyro = 0.3\naccel = 0.0\n"));
  check_kept_balancing(small);
}

TEST_CASE("GIVEN a wheel's encoder jumping by 500 counts WHEN the count arrives THEN FAULT kMotorDriver on that tick; GIVEN a 20-count jump (within the check) THEN it keeps balancing") {
  const FaultRun jump = run_with(fault("encoder_jump", kAt, 0.2, "wheel = \"left\"\ncounts = 500\n"));
  check_faulted(jump, FaultCode::kMotorDriver, jump.release_tick + kAtTicks, jump.release_tick + kAtTicks + 1);
  CHECK(jump.encoder_jumps >= 1);
  const FaultRun small = run_with(fault("encoder_jump", kAt, 0.2, "wheel = \"right\"\ncounts = 20\n"));
  check_kept_balancing(small);
  CHECK(small.encoder_jumps == 0);
}

TEST_CASE("GIVEN a driver that reboots mid-run WHEN it is back within 2 ms with its position at 0 THEN FAULT kMotorDriver; WHEN it stays silent THEN FAULT kEncoderStale; both with zero torque and idle drivers") {
  const FaultRun quick = run_with(fault("driver_reset", kAt, 0.002, "wheel = \"right\"\n"));
  check_faulted(quick, FaultCode::kMotorDriver, quick.release_tick + kAtTicks, quick.release_tick + kAtTicks + 4);
  const FaultRun slow = run_with(fault("driver_reset", kAt, 0.5, "wheel = \"left\"\n"));
  check_faulted(slow, FaultCode::kEncoderStale, slow.release_tick + kAtTicks + 5, slow.release_tick + kAtTicks + 6);
}

TEST_CASE("GIVEN torque frames lost WHEN for 20 ms THEN the drivers hold their input and it keeps balancing") {
  const FaultRun r = run_with(fault("torque_loss", kAt, 0.02));
  check_kept_balancing(r);
  CHECK(r.bus.torque_dropped == 40);
  // AND one wheel losing 30 % of its frames for a second
  const FaultRun some = run_with(fault("torque_loss", kAt, 1.0, "wheel = \"left\"\nloss = 0.3\n"));
  check_kept_balancing(some);
  CHECK(some.bus.torque_dropped > 200);
}

TEST_CASE("GIVEN the plant side bus-off WHEN for 3 ms THEN it keeps balancing; WHEN for 50 ms THEN FAULT kImuStale, and the drivers reach zero torque and idle as soon as the bus is back") {
  const FaultRun brief = run_with(fault("bus_off", kAt, 0.003));
  check_kept_balancing(brief);
  const FaultRun off = run_with(fault("bus_off", kAt, 0.05));
  // THEN the firmware's zero torque reaches the drivers on the first tick after the bus-off;
  // the idle request it sent into the dead bus is sent again on the next closed-loop
  // heartbeat (<= 100 ms)
  check_faulted(off, FaultCode::kImuStale, off.release_tick + kAtTicks + 5, off.release_tick + kAtTicks + 6,
                50 - 6 + 100 + 1);
  CHECK(off.fw.idle_resent >= 1);
}

TEST_CASE("GIVEN the SYNC source paused WHEN for 2 ticks THEN it keeps balancing; WHEN for 20 ticks THEN the missed ticks are overruns and FAULT kOverrun follows") {
  const FaultRun brief = run_with(fault("sync_pause", kAt, 0.002));
  check_kept_balancing(brief);
  CHECK(brief.fw.lost_sync_ticks == 2);
  const FaultRun paused = run_with(fault("sync_pause", kAt, 0.02));
  CHECK(paused.fw.lost_sync_ticks == 20);
  check_faulted(paused, FaultCode::kOverrun, paused.release_tick + kAtTicks + 20, paused.release_tick + kAtTicks + 23);
}

TEST_CASE("GIVEN every frame duplicated for 0.5 s WHEN running THEN the repeats are ignored (SYNC, IMU, drive frames) and it keeps balancing") {
  const FaultRun r = run_with(fault("duplicate", kAt, 0.5));
  check_kept_balancing(r);
  CHECK(r.bus.fault_extra > 500 * 5);
  CHECK(r.fw.repeated_syncs == 500);
  // AND a repeated IMU half never makes a second sample: it is left unpaired
  CHECK(r.imu_unpaired == 500);
  CHECK(r.imu_old == 0);
}

TEST_CASE("GIVEN sensor frames reordered for 0.5 s WHEN running THEN the overtaken IMU samples are not used and it keeps balancing") {
  const FaultRun r = run_with(fault("reorder", kAt, 0.5));
  check_kept_balancing(r);
  CHECK(r.imu_old == 250);
}

TEST_CASE("GIVEN a babbling node sending 100 frames a tick for 0.5 s WHEN running THEN every one is counted as unknown and it keeps balancing") {
  const FaultRun r = run_with(fault("babble", kAt, 0.5, "frames = 100\n"));
  check_kept_balancing(r);
  CHECK(r.bus.fault_extra == 50000);
  CHECK(r.fw.unknown_frames == 50000);
}

TEST_CASE("GIVEN a wheel count starting 3000 counts from the int32 limit WHEN ODrive 0.6's float position carries it THEN its 256-count resolution there is seen as jumps: FAULT kMotorDriver") {
  // 0.6 sends the position as float turns: near 2^31 counts a float step is 256 counts, which
  // the encoder check cannot tell from a jump. (0.5's integer count wraps cleanly: lockstep test.)
  const FaultRun r = run_with("[[fault]]\nkind = \"encoder_wrap\"\nwheel = \"right\"\ncounts = 3000\n"
                              "[[fault]]\nkind = \"encoder_wrap\"\nwheel = \"left\"\ncounts = -3000\n");
  REQUIRE(r.fault_tick >= 0);
  CHECK(static_cast<int>(r.fault) == static_cast<int>(FaultCode::kMotorDriver));
  CHECK(r.fault_enabled_ticks == 0);
  REQUIRE(r.stopped_tick >= 0);
  CHECK(r.stopped_tick - r.fault_tick <= 1);
}

TEST_CASE("GIVEN the same scenario and seed WHEN run twice THEN the faults fall on the same frames") {
  const std::string faults = fault("imu_loss", 0.5, 0.5, "loss = 0.2\n") + fault("torque_loss", 0.7, 0.5, "loss = 0.2\n") +
                             fault("babble", 0.2, 0.2, "frames = 7\n");
  const FaultRun a = run_with(faults);
  const FaultRun b = run_with(faults);
  CHECK(a.bus.sensor_dropped == b.bus.sensor_dropped);
  CHECK(a.bus.torque_dropped == b.bus.torque_dropped);
  CHECK(a.result.end_x_m == b.result.end_x_m);
  CHECK(a.bus.sensor_dropped > 0);
}

TEST_CASE("GIVEN 150 runs of random fault combinations WHEN the campaign runs THEN every run kept balancing or ended in FAULT with zero torque and idle drivers, and a second campaign of the same seed draws the same faults") {
  const Scenario base = parse_scenario(scenario_text("", 3.0), "campaign.toml");
  CampaignSpec spec;
  spec.runs = 150;
  spec.seed = 11;
  spec.window_s = 1.5;
  const CampaignResult r = run_campaign(base, spec);
  for (const CampaignCase& c : r.cases) {
    INFO("run " << c.index << ": " << c.note << "\n" << fault_schedule_toml(c.faults));
    CHECK(c.outcome != CampaignOutcome::kNeither);
  }
  // AND both outcomes occur (the draws reach both sides of what the firmware can bridge)
  CHECK(r.count(CampaignOutcome::kBalanced) > 10);
  CHECK(r.count(CampaignOutcome::kStopped) > 10);
  // AND the draws are the seed's
  CHECK(fault_schedule_toml(campaign_faults(spec, 17)) == fault_schedule_toml(r.cases[17].faults));
  // AND a case file's entries load back to the same faults
  const std::string again = fault_schedule_toml(
      parse_scenario(scenario_text(fault_schedule_toml(r.cases[17].faults)), "case.toml").faults);
  CHECK(again == fault_schedule_toml(r.cases[17].faults));
}

TEST_CASE("GIVEN bad [[fault]] entries WHEN loaded THEN one line naming the file, the line and the key") {
  auto error_of = [](const std::string& faults) {
    try {
      parse_scenario(scenario_text(faults), "bad.toml");
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK(error_of("[[fault]]\nkind = \"solar_flare\"\ntime = 1\nduration = 1\n").starts_with(
      "bad.toml:14: key 'fault[0].kind': unknown fault kind 'solar_flare' (expected one of imu_loss,"));
  CHECK(error_of("[[fault]]\nkind = \"imu_loss\"\ntime = 1\n") == "bad.toml:13: key 'fault[0].duration': missing");
  CHECK(error_of("[[fault]]\nkind = \"imu_loss\"\ntime = -1\nduration = 1\n") ==
        "bad.toml:15: key 'fault[0].time': must not be negative");
  CHECK(error_of("[[fault]]\nkind = \"imu_loss\"\ntime = 1\nduration = 1\nloss = 1.5\n") ==
        "bad.toml:17: key 'fault[0].loss': must be a fraction in (0, 1]");
  CHECK(error_of("[[fault]]\nkind = \"encoder_jump\"\ntime = 1\nduration = 1\ncounts = 5\n") ==
        "bad.toml:13: key 'fault[0].wheel': missing");
  CHECK(error_of("[[fault]]\nkind = \"driver_reset\"\ntime = 1\nduration = 1\nwheel = \"both\"\n") ==
        "bad.toml:17: key 'fault[0].wheel': unknown wheel 'both' (this kind acts on one wheel: expected left or right)");
  CHECK(error_of("[[fault]]\nkind = \"imu_jump\"\ntime = 1\nduration = 1\n") ==
        "bad.toml:14: key 'fault[0].kind': imu_jump needs a nonzero 'gyro' or 'accel'");
  CHECK(error_of("[[fault]]\nkind = \"babble\"\ntime = 1\nduration = 1\nframes = 1000\n").starts_with(
      "bad.toml:17: key 'fault[0].frames':"));
  CHECK(error_of("[[fault]]\nkind = \"encoder_wrap\"\nwheel = \"left\"\ncounts = 9\ntime = 1\n").starts_with(
      "bad.toml:17: key 'fault[0].time': unknown key"));
  CHECK(error_of("[[fault]]\nkind = \"bus_off\"\ntime = 1\nduration = 1\nloss = 0.5\n").starts_with(
      "bad.toml:17: key 'fault[0].loss': unknown key"));
  CHECK(error_of("[fault]\nkind = \"bus_off\"\n").starts_with("bad.toml:13: key 'fault': expected an array"));
}
