#include <doctest/doctest.h>

#include <string>

#include "scenario_files.hpp"
#include "sim_host/scenario/scenario_loader.hpp"

using namespace twip::sim;
using twip::test::kGoodScenario;
using twip::test::write_file;

namespace {

// The good scenario with `from` replaced by `to` (which must occur in it).
std::string edited(const std::string& from, const std::string& to) {
  std::string s = kGoodScenario;
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

// what() of the ScenarioError that loading `text` throws, or "" when it loads.
std::string error_of(const std::string& name, const std::string& text, std::string* path = nullptr) {
  const std::string p = write_file(name, text);
  if (path) *path = p;
  try {
    load_scenario(p);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

// The message is one line that starts "FILE:LINE: key 'KEY': " and contains `reason`.
void check_names(const std::string& name, const std::string& text, int line, const std::string& key,
                 const std::string& reason) {
  std::string path;
  const std::string msg = error_of(name, text, &path);
  INFO("message: " << msg);
  CHECK(msg.rfind(path + ":" + std::to_string(line) + ": key '" + key + "': ", 0) == 0);
  CHECK(msg.find(reason) != std::string::npos);
  CHECK(msg.find('\n') == std::string::npos);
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
