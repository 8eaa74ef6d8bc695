#include <doctest/doctest.h>

#include <string>
#include <tuple>
#include <vector>

#include "sim_host/scenario/scenario_error.hpp"
#include "sim_host/sweep/sweep_spec.hpp"
#include "sweep_files.hpp"

using namespace twip::sim;
using twip::test::kSmallSweep;
using twip::test::write_sweep_file;

namespace {

std::string edited(const std::string& from, const std::string& to) {
  std::string s = kSmallSweep;
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

// The sweep file `text` is rejected with one line "FILE:LINE: key 'KEY': ..." containing `reason`.
void check_rejected(const std::string& text, int line, const std::string& key, const std::string& reason) {
  const std::string path = write_sweep_file("bad.toml", text);
  std::string msg;
  try {
    load_sweep_spec(path);
  } catch (const ScenarioError& e) {
    msg = e.what();
  }
  INFO("message: " << msg);
  CHECK(msg.rfind(path + ":" + std::to_string(line) + ": key '" + key + "': ", 0) == 0);
  CHECK(msg.find(reason) != std::string::npos);
  CHECK(msg.find('\n') == std::string::npos);
}

}  // namespace

TEST_CASE("the shipped robustness sweep loads with issue 12's ranges") {
  const SweepSpec s = load_sweep_spec(TWIP_SCENARIO_DIR "/sweeps/robustness.toml");
  CHECK(s.cases == 1000);
  CHECK(s.controllers.size() == 4);
  REQUIRE(s.ranges[static_cast<std::size_t>(Perturbation::kGyroBiasY)]);
  CHECK(s.ranges[static_cast<std::size_t>(Perturbation::kGyroBiasY)]->hi == 0.02);
  CHECK(s.ranges[static_cast<std::size_t>(Perturbation::kAccelBiasZ)]->lo == -0.3);
  CHECK(s.ranges[static_cast<std::size_t>(Perturbation::kMb)]->lo == 0.8);
  CHECK(s.ranges[static_cast<std::size_t>(Perturbation::kPayloadMass)]->hi == 5.26);
  // AND what it does not declare stays nominal
  CHECK(!s.ranges[static_cast<std::size_t>(Perturbation::kLatency)]);
}

TEST_CASE("bad sweep files are one-line errors naming file, line and key") {
  check_rejected(edited("cases = 6", "cases = 0"), 2, "sweep.cases", "");
  check_rejected(edited("cases = 6", "cases = 6\nspeed = 1"), 3, "sweep.speed", "unknown key");
  check_rejected(edited("m_b = [0.8, 1.2]", "m_b = [1.2, 0.8]"), 20, "perturbations.m_b", "lo must not exceed hi");
  check_rejected(edited("m_b = [0.8, 1.2]", "m_b = [0.8]"), 20, "perturbations.m_b", "range [lo, hi]");
  check_rejected(edited("m_b = [0.8, 1.2]", "m_b = [0.0, 1.2]"), 20, "perturbations.m_b", "must lie within");
  check_rejected(edited("latency = [0, 3]", "latency = [0, 2.5]"), 31, "perturbations.latency", "whole numbers");
  check_rejected(edited("speed = [0.1, 0.5]", "speed = [0.1, 1.5]"), 35, "perturbations.speed", "must lie within");
  check_rejected(edited("m_b = [0.8, 1.2]", "mass = [0.8, 1.2]"), 20, "perturbations.mass", "unknown key");
  check_rejected(edited("kinds = [\"harmonic\", \"piecewise\"]", "kinds = [\"flat\"]"), 8, "ground.kinds", "expected");
  check_rejected(edited("controllers = [\"lqr\", \"lqr-epe\"]", "controllers = [\"pid\"]"), 5,
                 "sweep.controllers", "expected one of");
  check_rejected(edited("terms = [1, 2]", "terms = [1, 2]\nphase = [0, 1]"), 12, "ground.harmonic.phase",
                 "unknown key");
  check_rejected(edited("duration = 4.0", "duration = \"long\""), 4, "sweep.duration", "");
}

TEST_CASE("a bad [faults] table is one line naming its key") {
  const std::string base = twip::test::kSmallSweep;
  for (const auto& [extra, key, reason] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"max_faults = 0", "faults.max_faults", ""},
           {"window = 10.0", "faults.window", "shorter than [sweep] duration"},
           {"max_duration = 5.0", "faults.max_duration", "within [0.001, 1] s"},
           {"kinds = [\"imu_jump\"]", "faults.kinds", "unknown key"},
       }) {
    std::string msg;
    try {
      (void)parse_sweep_spec(base + "\n[faults]\n" + extra + "\n", "f.toml");
    } catch (const ScenarioError& e) {
      msg = e.what();
    }
    INFO(msg);
    CHECK(msg.find("key '" + key + "'") != std::string::npos);
    CHECK(msg.find(reason) != std::string::npos);
  }
}

TEST_CASE("a sweep file that is not TOML or not there is one line naming the file") {
  const std::string path = write_sweep_file("broken.toml", "[sweep\ncases = 1\n");
  CHECK_THROWS_WITH_AS(load_sweep_spec(path), doctest::Contains((path + ":1: malformed TOML").c_str()), ScenarioError);
  CHECK_THROWS_WITH_AS(load_sweep_spec("/nonexistent/sweep.toml"), doctest::Contains("no such file"), ScenarioError);
}
