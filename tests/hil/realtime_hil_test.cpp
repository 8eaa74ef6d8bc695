// Host-in-the-loop in real time: twip-plant paces itself on CLOCK_MONOTONIC and twip-fw runs
// its real-time loop (SCHED_FIFO when permitted) against it over UDP on 127.0.0.1. Timing
// quality is the benchmark's business (platform/linux/bench_jitter.sh); this test checks
// that the real-time mode works end to end and stops safely.
#include <doctest/doctest.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>

#include "tests/hil/hil_fixture.hpp"

using namespace twip::test;

TEST_CASE("GIVEN twip-fw and twip-plant both in real time WHEN twip-fw gets SIGTERM THEN it reports its timing, "
          "zeroes torque, idles the axes and exits 0") {
  // Only the rules are asserted, never how well this machine keeps time: the report's
  // quantiles are ordered and its overrun causes add up.
  const std::string dir = scratch_dir("realtime");
  const std::string scenario = scenario_copy(dir, "paper-piecewise", 60.0);
  ChildProcess plant({TWIP_PLANT_BIN, "--scenario", scenario, "--bus", "udp:127.0.0.1:0"});
  const uint16_t port = plant_port(plant.first_line(10s));
  REQUIRE(port != 0);
  ChildProcess fw({TWIP_FW_BIN, "--scenario", scenario, "--bus",
                   "udp:127.0.0.1:0,peer=127.0.0.1:" + std::to_string(port), "--log", dir + "/fw.csv",
                   "--candump", dir + "/fw.candump"});
  // The loop runs 3 s from its first tick, however long the start-up (mlockall) took: the
  // IMU calibration holds the robot in STANDBY for about 2 s.
  REQUIRE(fw.err_has("twip-fw: real time at 1000 Hz", 10s));
  std::this_thread::sleep_for(3000ms);
  fw.signal(SIGTERM);
  const auto rc = fw.wait(5s);
  INFO("twip-fw: " << fw.out() << fw.err());
  INFO("twip-plant: " << plant.out() << plant.err());
  REQUIRE(rc.has_value());
  CHECK(*rc == 0);

  std::smatch m;
  const std::string out = fw.out();
  REQUIRE(std::regex_search(out, m,
                            std::regex(R"(twip-fw: timing: ticks (\d+) period_us 1000 wake_latency_us p50 (\d+) p99 (\d+) )"
                                       R"(p99.9 (\d+) max ([0-9.]+); compute_us p50 \d+ p99 \d+ p99.9 \d+ max [0-9.]+; )"
                                       R"(overruns (\d+) \(late wake-ups (\d+), late finishes (\d+), ticks skipped (\d+)\))")));
  const uint64_t ticks = std::stoull(m[1].str());
  CHECK(ticks > 0u);
  CHECK(std::stod(m[2].str()) <= std::stod(m[3].str()));
  CHECK(std::stod(m[3].str()) <= std::stod(m[4].str()));
  CHECK(std::stod(m[4].str()) <= std::stod(m[5].str()) + 1.0);  // the max is exact, the bins are whole us
  const uint64_t overruns = std::stoull(m[6].str()), late_wake = std::stoull(m[7].str()),
                 late_finish = std::stoull(m[8].str()), skipped = std::stoull(m[9].str());
  CHECK(overruns <= late_wake + late_finish);
  CHECK(overruns >= std::max(late_wake, late_finish));
  CHECK(skipped >= late_wake);

  const auto rows = csv_rows(read_file(dir + "/fw.csv"));
  // One row per step; the wake-up that saw the signal runs no step.
  CHECK(rows.size() <= ticks);
  CHECK(rows.size() + 1 >= ticks);
  // The sensors arrived over the real-time link (BOOT was left), and the robot balanced
  // unless a timing fault came first: a stall of the plant's CPU of more than 5 ms makes the
  // IMU or encoders stale (fault 2, 3) and three overruns in a row fault (7), correctly.
  REQUIRE(!rows.empty());
  CHECK(std::any_of(rows.begin(), rows.end(), [](const auto& r) { return r.size() > 1 && r[1] != "0"; }));
  const bool balanced = std::any_of(rows.begin(), rows.end(), [](const auto& r) { return r.size() > 1 && r[1] == "2"; });
  if (!balanced) {
    const std::string fault = rows.back().size() > 2 ? rows.back()[2] : "";
    CHECK((fault == "2" || fault == "3" || fault == "7"));
  }

  const std::string dump = read_file(dir + "/fw.candump");
  INFO("candump: " << dump.substr(dump.size() > 400 ? dump.size() - 400 : 0));
  CHECK(ends_with_zero_torque_and_idle(candump_lines(dump)));
  plant.signal(SIGTERM);
  CHECK(plant.wait(5s).has_value());
  std::filesystem::remove_all(dir);
}
