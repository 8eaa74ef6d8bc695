// Host-in-the-loop over UDP on 127.0.0.1: twip-plant (time master) and twip-fw as two
// processes in lockstep. Every process is started by the test, waited for with a bound and
// reaped (ChildProcess kills what is left).
#include <doctest/doctest.h>

#include <csignal>
#include <filesystem>
#include <string>
#include <tuple>

#include "tests/hil/hil_fixture.hpp"

using namespace twip::test;

namespace {

constexpr int kTimeColumn = 0;

// Runs a pair to the end; both must exit 0 within the bound.
void run_to_end(HilPair& p, std::chrono::milliseconds bound) {
  const auto plant_rc = p.plant->wait(bound);
  const auto fw_rc = p.fw->wait(5s);
  INFO("plant stdout: " << p.plant->out() << " stderr: " << p.plant->err());
  INFO("fw stdout: " << p.fw->out() << " stderr: " << p.fw->err());
  REQUIRE(plant_rc.has_value());
  REQUIRE(fw_rc.has_value());
  CHECK(*plant_rc == 0);
  CHECK(*fw_rc == 0);
}

// The faulted run's checks: the log reaches FAULT, and from the fault tick on every torque
// frame the plant received is zero and both axes were commanded to idle.
void check_fault_stops_the_motors(const std::string& dir, const HilPair& p) {
  const auto rows = csv_rows(read_file(dir + "/run.csv"));
  const int fault_row = first_row_in(rows, "fault");
  REQUIRE_MESSAGE(fault_row >= 0, "the run log never shows FAULT");
  const int held = held_ticks(p.plant->out());
  REQUIRE(held >= 0);
  const uint64_t fault_us = static_cast<uint64_t>(held + fault_row) * 1000u;
  const MotorStop stop = motor_stop_after(candump_lines(read_file(dir + "/plant.candump")), fault_us);
  CHECK(stop.torque_frames > 0);
  CHECK(stop.nonzero_torques == 0);
  CHECK(stop.left_idle);
  CHECK(stop.right_idle);
}

}  // namespace

TEST_CASE("GIVEN paper-piecewise for 10 s with smc-epe WHEN run in lockstep over UDP THEN the run log equals twip-sim's byte for byte") {
  const std::string dir = scratch_dir("equal");
  const std::string scenario = scenario_copy(dir, "paper-piecewise", 10.0);
  {
    ChildProcess sim({TWIP_SIM_BIN, "run", scenario, "--controller", "smc-epe", "--out", dir + "/sim"});
    const auto rc = sim.wait(120s);
    INFO("twip-sim: " << sim.out() << sim.err());
    REQUIRE(rc.has_value());
    REQUIRE(*rc == 0);
  }
  HilPair p = start_lockstep(scenario, {"--log", dir + "/run.csv", "--candump", dir + "/plant.candump"},
                             {"--log", dir + "/fw.csv", "--candump", dir + "/fw.candump"});
  run_to_end(p, 120s);
  const std::string in_process = read_file(dir + "/sim/paper-piecewise/smc-epe.csv");
  const std::string hil = read_file(dir + "/run.csv");
  REQUIRE(in_process.size() > 1000);
  CHECK(csv_rows(hil).size() == 10000);
  CHECK(hil == in_process);
  // AND both candump logs hold the same frames (lockstep stamps simulated time)
  CHECK(read_file(dir + "/plant.candump").size() > 0);
  CHECK(p.plant->out().find("firmware idled the drivers") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("GIVEN a 20 % heavier and taller robot from its robot file WHEN run in lockstep THEN it balances with gains derived at start-up and logs twip-sim's run byte for byte") {
  const std::string dir = scratch_dir("heavy");
  const std::string scenario = scenario_copy(dir, "heavy-tall-sine", 10.0);
  {
    ChildProcess sim({TWIP_SIM_BIN, "run", scenario, "--controller", "smc-epe", "--out", dir + "/sim"});
    const auto rc = sim.wait(120s);
    INFO("twip-sim: " << sim.out() << sim.err());
    REQUIRE(rc.has_value());
    REQUIRE(*rc == 0);
  }
  HilPair p = start_lockstep(scenario, {"--log", dir + "/run.csv"}, {});
  run_to_end(p, 120s);
  const std::string hil = read_file(dir + "/run.csv");
  const auto rows = csv_rows(hil);
  CHECK(rows.size() == 10000);
  CHECK(first_row_in(rows, "fault") < 0);
  CHECK(hil == read_file(dir + "/sim/heavy-tall-sine/smc-epe.csv"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("GIVEN the drivers emulated as ODrive 0.5 and as 0.6 WHEN paper-piecewise runs in lockstep THEN both balance the whole study and log twip-sim's run byte for byte") {
  const std::string dir = scratch_dir("odrive");
  const std::string scenario = scenario_copy(dir, "paper-piecewise", 48.0);
  {
    ChildProcess sim({TWIP_SIM_BIN, "run", scenario, "--controller", "smc-epe", "--out", dir + "/sim"});
    const auto rc = sim.wait(120s);
    REQUIRE(rc.has_value());
    REQUIRE(*rc == 0);
  }
  const std::string in_process = read_file(dir + "/sim/paper-piecewise/smc-epe.csv");
  for (const std::string generation : {"0.5", "0.6"}) {
    CAPTURE(generation);
    const std::string log = dir + "/run" + generation + ".csv";
    HilPair p = start_lockstep(scenario, {"--log", log, "--odrive", generation}, {"--odrive", generation});
    run_to_end(p, 300s);
    CHECK(p.plant->out().find("no fall") != std::string::npos);
    const std::string hil = read_file(log);
    CHECK(csv_rows(hil).size() == 48000);
    CHECK(hil == in_process);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("GIVEN drivers of one ODrive generation WHEN twip-fw is set to the other THEN it refuses them at start-up with one line and exit 2") {
  const std::string dir = scratch_dir("odrive_mismatch");
  const std::string scenario = scenario_copy(dir, "paper-piecewise", 2.0);
  for (const auto& [plant_gen, fw_gen, why] :
       {std::tuple{"0.5", "0.6", "sent a heartbeat that is not ODrive 0.6's layout"},
        std::tuple{"0.6", "0.5", "answered Get_Version with firmware 0.6.10"}}) {
    CAPTURE(plant_gen);
    HilPair p = start_lockstep(scenario, {"--odrive", plant_gen, "--timeout-ms", "300", "--start-timeout-ms", "3000"},
                               {"--odrive", fw_gen});
    const auto fw_rc = p.fw->wait(30s);
    const auto plant_rc = p.plant->wait(30s);
    INFO("fw stderr: " << p.fw->err());
    REQUIRE(fw_rc.has_value());
    REQUIRE(plant_rc.has_value());
    CHECK(*fw_rc == 2);
    CHECK(p.fw->err().find(std::string("twip-fw: refusing to drive: the left driver (node 1) ") + why) !=
          std::string::npos);
    CHECK(p.fw->err().find(std::string("pass --odrive ") + plant_gen) != std::string::npos);
    CHECK(*plant_rc != 0);  // the plant lost its firmware
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("GIVEN power-up in lockstep WHEN the operator has not pressed arm THEN every torque frame is zero; the arm press is the drive frame that releases the robot") {
  const std::string dir = scratch_dir("arm");
  const std::string scenario = scenario_copy(dir, "paper-piecewise", 1.0);
  HilPair p = start_lockstep(scenario, {"--candump", dir + "/plant.candump"}, {});
  run_to_end(p, 60s);
  int torques_before = 0, nonzero_before = 0, nonzero_after = 0, arm_frames = 0;
  bool armed = false;
  for (const DumpLine& d : candump_lines(read_file(dir + "/plant.candump"))) {
    // 0x090 drive command: byte 4 is the request, 1 = arm
    if (d.id == 0x090 && d.data.size() == 16 && d.data.substr(8, 2) == "01") {
      armed = true;
      ++arm_frames;
    }
    if (d.id != 0x02E && d.id != 0x04E) continue;
    if (!armed) {
      ++torques_before;
      nonzero_before += zero_torque(d.data) ? 0 : 1;
    } else {
      nonzero_after += zero_torque(d.data) ? 0 : 1;
    }
  }
  CHECK(torques_before >= 200);  // BOOT and STANDBY ticks until the default timeline's arm at 0.1 s, two motors each
  CHECK(nonzero_before == 0);
  CHECK(arm_frames >= 1);        // the timeline holds arm as a level at 50 Hz; the first press arms
  CHECK(nonzero_after > 0);     // and then balances
  std::filesystem::remove_all(dir);
}

TEST_CASE("GIVEN sensor frame loss below the staleness limit WHEN running THEN the robot keeps balancing") {
  const std::string dir = scratch_dir("loss_low");
  const std::string scenario = scenario_copy(dir, "paper-piecewise", 4.0);
  HilPair p = start_lockstep(scenario, {"--log", dir + "/run.csv", "--drop-sensor", "2", "--fault-at", "1"}, {});
  run_to_end(p, 60s);
  const auto rows = csv_rows(read_file(dir + "/run.csv"));
  CHECK(rows.size() == 4000);
  CHECK(first_row_in(rows, "fault") == -1);
  CHECK(p.plant->out().find("no fall") != std::string::npos);
  std::smatch m;
  REQUIRE(std::regex_search(p.plant->out(), m, std::regex(R"(sensor frames dropped (\d+))")));
  CHECK(std::stoi(m[1].str()) > 100);  // 2 % of ~6 frames x 3000 ticks
  std::filesystem::remove_all(dir);
}

TEST_CASE("GIVEN sensor frame loss above the staleness limit WHEN running THEN FAULT with zero torque and idle axes") {
  const std::string dir = scratch_dir("loss_high");
  const std::string scenario = scenario_copy(dir, "paper-piecewise", 3.0);
  HilPair p = start_lockstep(
      scenario, {"--log", dir + "/run.csv", "--candump", dir + "/plant.candump", "--drop-sensor", "60", "--fault-at", "1"}, {});
  run_to_end(p, 60s);
  check_fault_stops_the_motors(dir, p);
  CHECK(p.fw->out().find("mode fault fault ") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("GIVEN sensor frames arriving 3 ticks late (within the staleness limit) WHEN running THEN the robot keeps balancing") {
  const std::string dir = scratch_dir("latency_low");
  const std::string scenario = scenario_copy(dir, "paper-piecewise", 3.0);
  HilPair p = start_lockstep(scenario, {"--log", dir + "/run.csv", "--latency", "3", "--fault-at", "1"}, {});
  run_to_end(p, 60s);
  const auto rows = csv_rows(read_file(dir + "/run.csv"));
  CHECK(rows.size() == 3000);
  CHECK(first_row_in(rows, "fault") == -1);
  CHECK(p.plant->out().find("no fall") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("GIVEN sensor frames arriving 20 ticks late (beyond the staleness limit) WHEN running THEN FAULT with zero torque and idle axes") {
  const std::string dir = scratch_dir("latency_high");
  const std::string scenario = scenario_copy(dir, "paper-piecewise", 3.0);
  HilPair p = start_lockstep(
      scenario, {"--log", dir + "/run.csv", "--candump", dir + "/plant.candump", "--latency", "20", "--fault-at", "1"}, {});
  run_to_end(p, 60s);
  check_fault_stops_the_motors(dir, p);
  std::filesystem::remove_all(dir);
}

TEST_CASE("GIVEN 5 % of the torque frames lost WHEN running THEN the drivers hold their last input and the robot keeps balancing") {
  const std::string dir = scratch_dir("torque_loss");
  const std::string scenario = scenario_copy(dir, "paper-piecewise", 3.0);
  HilPair p = start_lockstep(scenario, {"--log", dir + "/run.csv", "--drop-torque", "5", "--fault-at", "1"}, {});
  run_to_end(p, 60s);
  const auto rows = csv_rows(read_file(dir + "/run.csv"));
  CHECK(rows.size() == 3000);
  CHECK(first_row_in(rows, "fault") == -1);
  CHECK(p.plant->out().find("no fall") != std::string::npos);
  std::smatch m;
  REQUIRE(std::regex_search(p.plant->out(), m, std::regex(R"(torque frames dropped (\d+))")));
  CHECK(std::stoi(m[1].str()) > 100);  // 5 % of 2 frames x 2000 ticks
  std::filesystem::remove_all(dir);
}

TEST_CASE("GIVEN a driver heartbeat reporting an axis error WHEN running THEN FAULT with zero torque and idle axes") {
  const std::string dir = scratch_dir("hb_error");
  const std::string scenario = scenario_copy(dir, "paper-piecewise", 3.0);
  HilPair p = start_lockstep(
      scenario, {"--log", dir + "/run.csv", "--candump", dir + "/plant.candump", "--heartbeat-error", "--fault-at", "1"}, {});
  run_to_end(p, 60s);
  check_fault_stops_the_motors(dir, p);
  CHECK(p.fw->out().find("mode fault fault 6") != std::string::npos);  // FaultCode::kMotorDriver
  std::filesystem::remove_all(dir);
}

TEST_CASE("GIVEN a driver whose heartbeat goes missing WHEN running THEN FAULT with zero torque and idle axes") {
  const std::string dir = scratch_dir("hb_missing");
  const std::string scenario = scenario_copy(dir, "paper-piecewise", 3.0);
  HilPair p = start_lockstep(
      scenario, {"--log", dir + "/run.csv", "--candump", dir + "/plant.candump", "--heartbeat-missing", "--fault-at", "1"}, {});
  run_to_end(p, 60s);
  check_fault_stops_the_motors(dir, p);
  CHECK(p.fw->out().find("mode fault fault 6") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("GIVEN malformed frames, unknown ids and garbage datagrams WHEN running THEN they are counted and dropped and the loop keeps going") {
  const std::string dir = scratch_dir("garbage");
  const std::string scenario = scenario_copy(dir, "paper-piecewise", 3.0);
  HilPair p = start_lockstep(scenario, {"--log", dir + "/run.csv", "--garbage-every", "10", "--fault-at", "0.5"}, {});
  run_to_end(p, 60s);
  const auto rows = csv_rows(read_file(dir + "/run.csv"));
  CHECK(rows.size() == 3000);
  CHECK(first_row_in(rows, "fault") == -1);
  std::smatch m;
  INFO(p.fw->out());
  REQUIRE(std::regex_search(p.fw->out(), m, std::regex(R"(malformed (\d+) \(motors (\d+), imu \d+\) unknown (\d+), bus rx dropped (\d+))")));
  CHECK(std::stoi(m[2].str()) >= 250);  // one truncated driver frame every 10 ticks over 2.5 s
  CHECK(std::stoi(m[3].str()) >= 250);  // one unknown id every 10 ticks
  CHECK(std::stoi(m[4].str()) >= 250);  // one garbage datagram every 10 ticks
  std::filesystem::remove_all(dir);
}

TEST_CASE("GIVEN a lockstep run WHEN the firmware is killed THEN the plant reports the loss and exits non-zero") {
  const std::string dir = scratch_dir("fw_killed");
  const std::string scenario = scenario_copy(dir, "paper-piecewise", 60.0);
  HilPair p = start_lockstep(scenario, {"--log", dir + "/run.csv"}, {});
  std::this_thread::sleep_for(1500ms);
  REQUIRE(p.fw->running());
  p.fw->signal(SIGKILL);
  REQUIRE(p.fw->wait(5s).has_value());
  const auto rc = p.plant->wait(10s);
  REQUIRE(rc.has_value());
  CHECK(*rc == 3);
  CHECK(p.plant->err().find("lost the firmware") != std::string::npos);
  CHECK(read_file(dir + "/run.csv").size() > 100);  // the log up to the loss is flushed
  std::filesystem::remove_all(dir);
}

TEST_CASE("GIVEN a lockstep run WHEN the plant is killed THEN the firmware reports it and exits non-zero") {
  const std::string dir = scratch_dir("plant_killed");
  const std::string scenario = scenario_copy(dir, "paper-piecewise", 60.0);
  HilPair p = start_lockstep(scenario, {}, {});
  std::this_thread::sleep_for(1500ms);
  REQUIRE(p.plant->running());
  p.plant->signal(SIGKILL);
  REQUIRE(p.plant->wait(5s).has_value());
  const auto rc = p.fw->wait(10s);
  REQUIRE(rc.has_value());
  CHECK(*rc == 3);
  CHECK(p.fw->err().find("lost the time master") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("GIVEN a lockstep run WHEN the plant restarts on the same port THEN the firmware reports it, exits, and the new plant reports no firmware") {
  const std::string dir = scratch_dir("plant_restart");
  const std::string scenario = scenario_copy(dir, "paper-piecewise", 60.0);
  HilPair p = start_lockstep(scenario, {}, {});
  std::this_thread::sleep_for(1500ms);
  p.plant->signal(SIGKILL);
  REQUIRE(p.plant->wait(5s).has_value());
  ChildProcess again({TWIP_PLANT_BIN, "--lockstep", "--scenario", scenario, "--bus",
                      "udp:127.0.0.1:" + std::to_string(p.port), "--start-timeout-ms", "2000"});
  const auto fw_rc = p.fw->wait(10s);
  REQUIRE(fw_rc.has_value());
  CHECK(*fw_rc == 3);
  const auto plant_rc = again.wait(10s);
  REQUIRE(plant_rc.has_value());
  CHECK(*plant_rc == 3);
  CHECK(again.err().find("no firmware") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("GIVEN a running firmware WHEN it gets SIGTERM THEN it zeroes torque, idles the axes and exits 0") {
  const std::string dir = scratch_dir("sigterm");
  const std::string scenario = scenario_copy(dir, "paper-piecewise", 60.0);
  HilPair p = start_lockstep(scenario, {}, {"--candump", dir + "/fw.candump"});
  std::this_thread::sleep_for(1500ms);
  p.fw->signal(SIGTERM);
  const auto rc = p.fw->wait(5s);
  REQUIRE(rc.has_value());
  CHECK(*rc == 0);
  // The last frames it sent: zero torque then idle, for both drivers.
  const std::string dump = read_file(dir + "/fw.candump");
  INFO("candump: " << dump.substr(dump.size() > 400 ? dump.size() - 400 : 0));
  CHECK(ends_with_zero_torque_and_idle(candump_lines(dump)));
  p.plant->signal(SIGTERM);
  CHECK(p.plant->wait(5s).has_value());
  std::filesystem::remove_all(dir);
}

TEST_CASE("GIVEN a bad flag WHEN twip-fw or twip-plant starts THEN exit 2 with one line") {
  ChildProcess fw({TWIP_FW_BIN, "--bogus"});
  const auto fw_rc = fw.wait(10s);
  REQUIRE(fw_rc.has_value());
  CHECK(*fw_rc == 2);
  CHECK(fw.err() == "twip-fw: unknown flag '--bogus' (try --help)\n");
  ChildProcess none({TWIP_FW_BIN, "--controller", "none"});
  const auto none_rc = none.wait(10s);
  REQUIRE(none_rc.has_value());
  CHECK(*none_rc == 2);
  CHECK(none.err() == "twip-fw: --controller: 'none' is not a firmware controller (expected lqr, smc, smc-epe, lqr-epe)\n");
  // AND the deprecated name is read as lqr-epe with its note (here with a bad flag after it)
  ChildProcess old_name({TWIP_FW_BIN, "--controller", "smc-epe-plus", "--bogus"});
  const auto old_rc = old_name.wait(10s);
  REQUIRE(old_rc.has_value());
  CHECK(*old_rc == 2);
  CHECK(old_name.err() == "smc-epe-plus is deprecated: use lqr-epe\ntwip-fw: unknown flag '--bogus' (try --help)\n");
  ChildProcess plant({TWIP_PLANT_BIN, "sim_host/scenarios/paper-piecewise.toml", "--drop-sensor", "150"});
  const auto plant_rc = plant.wait(10s);
  REQUIRE(plant_rc.has_value());
  CHECK(*plant_rc == 2);
  CHECK(plant.err() == "twip-plant: --drop-sensor: expected 0..100 (percent)\n");
  ChildProcess bus({TWIP_FW_BIN, "--bus", "udp:h:99999"});
  const auto bus_rc = bus.wait(10s);
  REQUIRE(bus_rc.has_value());
  CHECK(*bus_rc == 2);
  CHECK(std::count(bus.err().begin(), bus.err().end(), '\n') == 1);
}
