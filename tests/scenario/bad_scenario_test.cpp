#include <doctest/doctest.h>

#include <string>

#include "scenario_errors.hpp"
#include "scenario_files.hpp"
#include "sim_host/plant/terrain.hpp"
#include "sim_host/scenario/physical_envelope.hpp"
#include "sim_host/scenario/scenario_loader.hpp"

using namespace twip::sim;
using twip::test::kGoodScenario;
using twip::test::check_names;
using twip::test::error_of;
using twip::test::write_file;

namespace {

// The good scenario with `from` replaced by `to` (which must occur in it).
std::string edited(const std::string& from, const std::string& to) {
  std::string s = kGoodScenario;
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}


}  // namespace

TEST_CASE("the good scenario the bad ones are made from loads") {
  CHECK(error_of("good.toml", kGoodScenario).empty());
}

TEST_CASE("a missing key is named with its table's line") {
  check_names("missing.toml", edited("seed = 3\n", ""), 14, "run.seed", "missing");
  check_names("missing_table.toml", edited("[reference]\nspeed = 0.3\n", ""), 1, "reference", "missing");
}

TEST_CASE("a value of the wrong type is rejected") {
  check_names("type.toml", edited("theta_b = 0.1", "theta_b = \"0.1\""), 6, "initial.theta_b",
              "expected a number, got a string");
  check_names("type_int.toml", edited("seed = 3", "seed = 3.5"), 16, "run.seed", "expected an integer");
  check_names("type_table.toml", "run = 3\n" + edited("[run]", "[xrun]"), 1, "run", "expected a table, got an integer");
}

TEST_CASE("an unknown key or table is an error, never ignored") {
  check_names("unknown.toml", edited("speed = 0.3\n", "speed = 0.3\nspead = 1\n"), 10, "reference.spead",
              "unknown key");
  check_names("unknown_table.toml", std::string(kGoodScenario) + "[gains]\nk = 1\n", 17, "gains", "unknown key");
  // a key of another terrain kind is unknown to this one
  check_names("other_kind.toml", edited("kind = \"flat\"", "kind = \"flat\"\npoints = [[0, 0], [1, 0]]"), 3,
              "terrain.points", "unknown key");
}

TEST_CASE("unphysical numbers are rejected") {
  check_names("mass.toml", std::string(kGoodScenario) + "\n[robot]\nm_b = -26.3\n", 19, "robot.m_b",
              "must be positive");
  check_names("nan.toml", edited("theta_b = 0.1", "theta_b = nan"), 6, "initial.theta_b", "must be finite");
  check_names("inf.toml", edited("speed = 0.3", "speed = inf"), 9, "reference.speed", "must be finite");
  check_names("duration.toml", edited("duration = 1.0", "duration = 0"), 15, "run.duration", "must be positive");
  check_names("tilt.toml", edited("theta_b = 0.1", "theta_b = 2.0"), 6, "initial.theta_b", "pi/2");
  check_names("coulomb_width.toml", std::string(kGoodScenario) + "\n[motor]\ncoulomb_width = 0\n", 19,
              "motor.coulomb_width", "must be positive");
}

TEST_CASE("terrain violating eq (13) or eq (12) is rejected, naming x") {
  // GIVEN a piecewise ground with a 45 deg segment from x = 1 to x = 2 (alpha_max 35 deg)
  check_names("steep.toml",
              edited("kind = \"flat\"", "kind = \"piecewise\"\npoints = [[-1, 0], [1, 0], [2, 1], [4, 1]]"), 3,
              "terrain.points", "x = 1 m");
  // GIVEN a sinusoid of 3 cm amplitude and 0.3 m wavelength: slope A k = 0.63 (32 deg) is
  // allowed, but the troughs' radius 1/(A k^2) = 0.076 m is below the wheel radius 0.107 m
  const std::string sharp = error_of(
      "sharp.toml", edited("kind = \"flat\"", "kind = \"harmonic\"\nterms = [{ kind = \"cos\", amplitude = 0.03, "
                                             "wavelength = 0.3 }]"));
  INFO(sharp);
  CHECK(sharp.find(":3: key 'terrain.terms': ") != std::string::npos);
  CHECK(sharp.find("radius of curvature") != std::string::npos);
  CHECK(sharp.find("x = ") != std::string::npos);
  // GIVEN a flat ramp steeper than alpha_max
  check_names("ramp.toml", edited("kind = \"flat\"", "kind = \"flat\"\nslope = 0.7"), 3, "terrain.slope",
              "exceeds alpha_max");
}

TEST_CASE("structural terrain errors name the element") {
  check_names("order.toml",
              edited("kind = \"flat\"", "kind = \"piecewise\"\npoints = [[-1, 0], [1, 0], [0.5, 0]]"), 3,
              "terrain.points[2]", "increase");
  check_names("term.toml",
              edited("kind = \"flat\"", "kind = \"harmonic\"\nterms = [{ kind = \"tan\", amplitude = 0.1, "
                                       "wavelength = 2 }]"),
              3, "terrain.terms[0].kind", "\"cos\" or \"sin\"");
  check_names("start.toml",
              edited("kind = \"flat\"", "kind = \"piecewise\"\npoints = [[1, 0], [3, 0.1]]"), 6, "initial.x",
              "must lie on the terrain");
}

TEST_CASE("malformed TOML, unknown names and missing files give one line naming the file") {
  std::string path;
  const std::string msg = error_of("malformed.toml", edited("[initial]", "[initial"), &path);
  CHECK(msg.rfind(path + ":4: malformed TOML", 0) == 0);
  CHECK(msg.find('\n') == std::string::npos);
  check_names("controller.toml", edited("kind = \"none\"", "kind = \"pid\""), 12, "controller.kind",
              "unknown controller 'pid'");
  check_names("model.toml", std::string(kGoodScenario) + "[plant]\nmodel = \"exact\"\n", 18, "plant.model",
              "\"terrain\", \"paper\" or \"mujoco\"");
  try {
    load_scenario("/nonexistent/dir/x.toml");
    FAIL("no error");
  } catch (const ScenarioError& e) {
    CHECK(std::string(e.what()).rfind("/nonexistent/dir/x.toml: ", 0) == 0);
  }
}

TEST_CASE("the steering keys load, and bad ones are named") {
  // GIVEN a yaw-rate step and a robot with its own track and yaw inertia
  const std::string p = write_file(
      "steer.toml", edited("speed = 0.3\n", "speed = 0.3\nyaw_rate = -0.5\nyaw_rate_from = 2.5\n") +
                        "\n[robot]\ntrack = 0.6\nI_bz = 0.9\n");
  const Scenario s = load_scenario(p);
  CHECK(s.reference.yaw_rate_radps == -0.5);
  CHECK(s.reference.yaw_rate_at(2.4) == 0.0);
  CHECK(s.reference.yaw_rate_at(2.5) == -0.5);
  CHECK(s.plant.robot.track_m == 0.6);
  CHECK(s.plant.robot.I_bz == 0.9);
  // THEN out-of-range or meaningless values are errors naming the key
  check_names("yaw_fast.toml", edited("speed = 0.3\n", "speed = 0.3\nyaw_rate = 3.5\n"), 10, "reference.yaw_rate",
              "[-3, 3]");
  check_names("yaw_from_alone.toml", edited("speed = 0.3\n", "speed = 0.3\nyaw_rate_from = 1\n"), 10,
              "reference.yaw_rate_from", "nonzero");
  check_names("yaw_from_neg.toml", edited("speed = 0.3\n", "speed = 0.3\nyaw_rate = 0.5\nyaw_rate_from = -1\n"),
              11, "reference.yaw_rate_from", "must not be negative");
  check_names("track.toml", std::string(kGoodScenario) + "\n[robot]\ntrack = 0\n", 19, "robot.track",
              "must be positive");
}

TEST_CASE("a robot, motor or sensor outside the physical envelope is rejected, naming the key and the range") {
  // The absurd settings of issue 14: each ran (and fell, or never released) before.
  struct Case {
    const char* table;
    const char* key_value;
    const char* key;
  };
  for (const Case& c : {Case{"robot", "l_c = 1e6", "robot.l_c"}, Case{"robot", "r = 1e-6", "robot.r"},
                        Case{"robot", "g = 1e9", "robot.g"}, Case{"robot", "m_b = 1e5", "robot.m_b"},
                        Case{"robot", "I_b = 1e-9", "robot.I_b"}, Case{"robot", "m_w = 1e-3", "robot.m_w"},
                        Case{"motor", "torque_limit = 1e-9", "motor.torque_limit"},
                        Case{"motor", "lag = 1e6", "motor.lag"},
                        Case{"sensors", "latency = 1000", "sensors.latency"},
                        Case{"sensors", "counts_per_rev = 1", "sensors.counts_per_rev"},
                        Case{"sensors", "gyro_bias = [0.0, 5.0, 0.0]", "sensors.gyro_bias"}}) {
    INFO(c.key_value);
    check_names(std::string(c.table) + ".toml",
                std::string(kGoodScenario) + "\n[" + c.table + "]\n" + c.key_value + "\n", 19, c.key,
                "must be within [");
  }
}

TEST_CASE("a ground whose validation or run would be slow is rejected at once") {
  // wavelength 1e-4 / 1e-7 hung twip-sim run past 20 s; 1e-300 overflowed the validation grid
  for (const char* w : {"1e-4", "1e-7", "1e-300", "0.09"}) {
    INFO(w);
    check_names("short_wave.toml",
                edited("kind = \"flat\"", std::string("kind = \"harmonic\"\nterms = [{ kind = \"cos\", amplitude = 0.0, "
                                                      "wavelength = ") + w + " }]"),
                3, "terrain.terms[0].wavelength", "must be within [0.1, ");
  }
  // 20 000 terms: each costs every plant step and the validation grid
  std::string terms;
  for (int i = 0; i < 20000; ++i) terms += std::string(i ? ", " : "") + "{ kind = \"cos\", amplitude = 0.0, wavelength = 2.0 }";
  check_names("many_terms.toml", edited("kind = \"flat\"", "kind = \"harmonic\"\nterms = [" + terms + "]"), 3,
              "terrain.terms", "must be within [1, 32] terms");
  // terrain_violation itself bounds the grid, whoever calls it (a sweep builds grounds in memory)
  TerrainSpec spec;
  spec.kind = TerrainKind::kHarmonic;
  spec.terms.assign(1, HarmonicTerm{});
  spec.terms[0].wavelength_m = 1e-300;
  CHECK(terrain_violation(spec).find("below 0.1 m") != std::string::npos);
  spec.terms.assign(33, HarmonicTerm{});
  CHECK(terrain_violation(spec).find("33 terms") != std::string::npos);
}

TEST_CASE("a run shorter than one tick, a release tilt the supervisor never balances and a speed past the firmware's limit are rejected") {
  check_names("tick.toml", edited("duration = 1.0", "duration = 1e-9"), 15, "run.duration", "at least one control tick");
  // GIVEN a controller: the supervisor enters BALANCE only within 0.25 rad
  std::string release = edited("kind = \"none\"", "kind = \"lqr\"");
  release.replace(release.find("theta_b = 0.1"), 13, "theta_b = 1.5707");
  check_names("release.toml", release, 6, "initial.theta_b", "never release");
  // without one (the plant alone) any tilt below pi/2 is a valid experiment
  CHECK(error_of("release_none.toml", edited("theta_b = 0.1", "theta_b = 1.5")).empty());
  // [reference] speed = 1.5 ran silently at the firmware's 1.0 m/s
  check_names("fast.toml", edited("speed = 0.3", "speed = 1.5"), 9, "reference.speed",
              "beyond the firmware's limit of 1");
  CHECK(error_of("limit.toml", edited("speed = 0.3", "speed = -1.0")).empty());
}

TEST_CASE("envelope_violation checks a scenario changed after loading (overrides, another controller)") {
  Scenario s = parse_scenario(kGoodScenario, "good.toml");
  CHECK(envelope_violation(s).ok());
  s.plant.motor.torque_limit_nm = 0.0005;  // --torque-limit 0.001: both motors
  CHECK(envelope_violation(s).key == "motor.torque_limit");
  s = parse_scenario(kGoodScenario, "good.toml");
  s.initial.theta_b_rad = 0.5;
  CHECK(envelope_violation(s).ok());  // no controller
  s.controller = twip::ControllerKind::kLqr;
  CHECK(envelope_violation(s).key == "initial.theta_b");
  s = parse_scenario(kGoodScenario, "good.toml");
  s.run.duration_s = 1e-4;
  CHECK(envelope_violation(s).text().find("run.duration = 0.0001: must be within [0.001, ") == 0);
}

TEST_CASE("text from the file cannot split the one-line error") {
  // GIVEN a controller name holding a newline (a TOML escape)
  const std::string msg = error_of("newline.toml", edited("kind = \"none\"", "kind = \"no\\nne\""));
  INFO(msg);
  CHECK(msg.find("unknown controller 'no ne'") != std::string::npos);
  CHECK(msg.find('\n') == std::string::npos);
}
