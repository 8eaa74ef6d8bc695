// Scheduled faults in lockstep HIL: twip-plant injects a scenario's [[fault]] entries with
// the same bus node twip-sim runs in process, so the run log is twip-sim's byte for byte;
// the plant's candump holds every frame of the run (lockstep never drops a line).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/hil/hil_fixture.hpp"

using namespace twip::test;

namespace {

const char* kFaultScenario = R"([terrain]
kind = "flat"
[initial]
x = 0
theta_b = 0.05
[reference]
speed = 0.3
[controller]
kind = "lqr"
[run]
duration = 4.0
seed = 3
[[fault]]
kind = "babble"
time = 0.2
duration = 0.1
frames = 20
[[fault]]
kind = "duplicate"
time = 0.4
duration = 0.1
[[fault]]
kind = "reorder"
time = 0.6
duration = 0.1
[[fault]]
kind = "imu_loss"
time = 0.8
duration = 0.004
[[fault]]
kind = "torque_loss"
time = 1.0
duration = 0.02
[[fault]]
kind = "sync_pause"
time = 1.2
duration = 0.002
[[fault]]
kind = "imu_jump"
time = 1.4
duration = 0.003
gyro = 10
[[fault]]
kind = "bus_off"
time = 2.0
duration = 0.05
)";

}  // namespace

TEST_CASE("GIVEN a scenario with eight scheduled faults WHEN run in lockstep over UDP THEN the log equals twip-sim's in-process run byte for byte, the candump holds every injected frame, and after the bus-off FAULT every torque is zero and both axes go idle") {
  const std::string dir = scratch_dir("faults");
  const std::string scenario = dir + "/faults.toml";
  std::ofstream(scenario) << kFaultScenario;
  {
    ChildProcess sim({TWIP_SIM_BIN, "run", scenario, "--out", dir + "/sim", "--no-plots"});
    const auto rc = sim.wait(120s);
    INFO("twip-sim: " << sim.out() << sim.err());
    REQUIRE(rc.has_value());
    REQUIRE(*rc == 0);
  }
  HilPair p = start_lockstep(scenario, {"--log", dir + "/run.csv", "--candump", dir + "/plant.candump"}, {});
  const auto plant_rc = p.plant->wait(120s);
  const auto fw_rc = p.fw->wait(5s);
  INFO("plant: " << p.plant->out() << p.plant->err());
  INFO("fw: " << p.fw->out() << p.fw->err());
  REQUIRE(plant_rc.has_value());
  REQUIRE(fw_rc.has_value());
  CHECK(*plant_rc == 0);
  CHECK(*fw_rc == 0);

  const std::string hil = read_file(dir + "/run.csv");
  const std::string in_process = read_file(dir + "/sim/faults/lqr.csv");
  REQUIRE(in_process.size() > 1000);
  CHECK(hil == in_process);

  // THEN the run reached FAULT after the bus-off began (2 s after the release)
  const auto rows = csv_rows(hil);
  const int release = first_row_in(rows, "balance");
  const int fault = first_row_in(rows, "fault");
  REQUIRE(release >= 0);
  REQUIRE(fault >= 0);
  CHECK(fault - release >= 2000 + 5);
  CHECK(fault - release <= 2000 + 7);
  // AND no FAULT before it: the seven faults before the bus-off were bridged
  for (int i = release; i < fault; ++i) CHECK(rows[static_cast<size_t>(i)][kModeColumn] == "balance");

  const int held = held_ticks(p.plant->out());
  REQUIRE(held >= 0);
  const auto lines = candump_lines(read_file(dir + "/plant.candump"));
  int babble = 0, syncs = 0;
  for (const DumpLine& d : lines) {
    if (d.id == 0x7F0) ++babble;
    if (d.id == 0x080) ++syncs;
  }
  const MotorStop stop = motor_stop_after(lines, static_cast<uint64_t>(held + fault) * 1000u);
  // AND the candump holds the babbler's 20 frames a tick for 100 ticks, and one SYNC a tick
  // (held ticks included) but for the 2 paused, plus the 100 duplicates
  CHECK(babble == 2000);
  const int ticks = static_cast<int>(rows.size());
  CHECK(syncs == held + ticks - 2 + 100);
  CHECK(stop.torque_frames > 0);
  CHECK(stop.nonzero_torques == 0);
  CHECK(stop.left_idle);
  CHECK(stop.right_idle);
  CHECK(p.plant->out().find("faults: ") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("GIVEN ODrive 0.5 drivers whose counts start 3000 counts from the int32 limit WHEN the robot drives across it in lockstep THEN both counts wrap, it keeps balancing, and its position follows the run without the wrap") {
  const std::string dir = scratch_dir("wrap");
  std::string base = kFaultScenario;
  base = base.substr(0, base.find("[[fault]]"));
  std::ofstream(dir + "/nowrap.toml") << base;
  // The left motor counts up driving forward, the right (mirrored) down.
  std::ofstream(dir + "/wrap.toml") << base << "[[fault]]\nkind = \"encoder_wrap\"\nwheel = \"left\"\ncounts = 3000\n"
                                    << "[[fault]]\nkind = \"encoder_wrap\"\nwheel = \"right\"\ncounts = -3000\n";
  std::vector<std::vector<std::string>> rows[2];
  int i = 0;
  for (const std::string name : {"wrap", "nowrap"}) {
    CAPTURE(name);
    const std::string log = dir + "/" + name + ".csv";
    HilPair p = start_lockstep(dir + "/" + name + ".toml", {"--log", log, "--odrive", "0.5"}, {"--odrive", "0.5"});
    const auto plant_rc = p.plant->wait(120s);
    const auto fw_rc = p.fw->wait(5s);
    INFO("plant: " << p.plant->out() << p.plant->err());
    REQUIRE(plant_rc.has_value());
    REQUIRE(fw_rc.has_value());
    CHECK(*plant_rc == 0);
    CHECK(p.plant->out().find("no fall") != std::string::npos);
    if (name == "wrap") CHECK(p.plant->out().find(", 2 encoder count wraps") != std::string::npos);
    rows[i++] = csv_rows(read_file(log));
  }
  REQUIRE(rows[0].size() == rows[1].size());
  REQUIRE(rows[0].size() == 4000);
  constexpr int kPosColumn = 10;
  double worst = 0.0;
  for (size_t k = 0; k < rows[0].size(); ++k) {
    CHECK(rows[0][k][kModeColumn] == "balance");
    worst = std::max(worst, std::fabs(std::stod(rows[0][k][kPosColumn]) - std::stod(rows[1][k][kPosColumn])));
  }
  // THEN the same run but for float rounding (the count's phase within a turn differs)
  CHECK(worst < 1e-4);
  std::filesystem::remove_all(dir);
}
