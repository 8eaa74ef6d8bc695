#include "sim_host/plant/terrain.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "sim_host/plant/twip_plant.hpp"
#include "sim_host/tools/plant_convergence/study_setup.hpp"

using namespace twip::sim;

namespace {

// The x named by "... at x = <x> m ...".
double named_x(const std::string& msg) {
  const auto at = msg.find("at x = ");
  REQUIRE(at != std::string::npos);
  return std::strtod(msg.c_str() + at + 7, nullptr);
}

TerrainSpec cosine(double amplitude, double wavelength) {
  TerrainSpec t;
  t.kind = TerrainKind::kHarmonic;
  t.terms = {HarmonicTerm{false, amplitude, wavelength, 0.0}};
  return t;
}

}  // namespace

TEST_CASE("terrain validation accepts the paper's two terrains") {
  CHECK(terrain_violation(study::paper_sine()) == "");
  CHECK(terrain_violation(study::paper_piecewise()) == "");
  TerrainSpec ramp;
  ramp.flat_slope_rad = 0.5;
  CHECK(terrain_violation(ramp) == "");
}

TEST_CASE("a sinusoid sharper than the wheel is rejected at a valley bottom (eq 12)") {
  // GIVEN z = 0.03 cos(2 pi x / 0.3): slope 32 deg (allowed) but valley radius
  // 1 / (A k^2) = 0.076 m < r = 0.107 m
  const std::string msg = terrain_violation(cosine(0.03, 0.3));
  CHECK(msg.find("radius of curvature 0.0") == 0);
  CHECK(msg.find("below the wheel radius 0.107 m") != std::string::npos);
  // THEN the x named is a valley bottom, cos(k x) = -1, to the grid spacing
  const double k = 2.0 * 3.14159265358979323846 / 0.3;
  CHECK(std::cos(k * named_x(msg)) < -0.999);
  // AND the same ground at its crests (convex) is no violation: only concave parts count
  CHECK(terrain_violation(cosine(0.03, 0.3), 0.05) == "");
}

TEST_CASE("a sinusoid steeper than alpha_max is rejected where it is steepest") {
  // GIVEN z = 0.2 cos(2 pi x / 1.5): max slope atan(0.2 k) = 39.96 deg > 35 deg
  const std::string msg = terrain_violation(cosine(0.2, 1.5));
  CHECK(msg.find("slope 40.0 deg exceeds alpha_max 35.0 deg at x = ") == 0);
  const double k = 2.0 * 3.14159265358979323846 / 1.5;
  CHECK(std::fabs(std::sin(k * named_x(msg))) > 0.999);  // steepest where |sin| = 1
}

TEST_CASE("a piecewise segment steeper than alpha_max is rejected, naming its x (eq 13)") {
  TerrainSpec t;
  t.kind = TerrainKind::kPiecewise;
  t.points = {{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.8}, {3.0, 0.8}};
  const std::string msg = terrain_violation(t);
  CHECK(msg.find("slope 38.7 deg exceeds alpha_max 35.0 deg at x = 1 m") == 0);
}

TEST_CASE("a segment shorter than the wheel needs between two concave corners is rejected") {
  TerrainSpec t;
  t.kind = TerrainKind::kPiecewise;
  t.points = {{0.0, 0.0}, {1.0, 0.0}, {1.01, 0.003}, {3.0, 1.0}};
  CHECK(terrain_violation(t).find("segment from x = 1 m to x = 1.01 m is too short") == 0);
}

TEST_CASE("malformed terrains and configs are one-line errors, not crashes") {
  TerrainSpec t;
  t.kind = TerrainKind::kPiecewise;
  t.points = {{0.0, 0.0}, {0.0, 1.0}};
  CHECK(terrain_violation(t).find("increasing x") != std::string::npos);
  t.points = {{0.0, 0.0}};
  CHECK(terrain_violation(t) != "");
  CHECK(terrain_violation(cosine(0.1, 0.0)) != "");
  CHECK(terrain_violation(cosine(NAN, 1.0)) != "");
  // AND the plant refuses to be built on them, or from a bad state
  PlantConfig c;
  c.terrain = cosine(0.2, 1.5);
  CHECK_THROWS_AS(TwipPlant(c, 0.0, PlantState{}), std::invalid_argument);
  c = PlantConfig{};
  c.substeps = 0;
  CHECK_THROWS_AS(TwipPlant(c, 0.0, PlantState{}), std::invalid_argument);
  c = PlantConfig{};
  c.robot.m_b = -1.0;
  CHECK_THROWS_WITH(TwipPlant(c, 0.0, PlantState{}), "robot parameter m_b is invalid");
  c = PlantConfig{};
  CHECK_THROWS_AS(TwipPlant(c, 0.0, PlantState{0.0, NAN, 0.0, 0.0}), std::invalid_argument);
  // a contact x inside a concave corner's blind zone cannot be reached by the wheel
  c.terrain = study::paper_piecewise();
  CHECK_THROWS_AS(TwipPlant(c, 3.0, PlantState{}), std::invalid_argument);
  TwipPlant ok(c, 0.0, PlantState{});
  CHECK_THROWS_AS(ok.step({NAN, 0.0}), std::invalid_argument);
}

TEST_CASE("GIVEN a ground just checked WHEN it is checked again, changed in one term, or with another wheel THEN each answer is the one a first check gives") {
  TerrainSpec t = cosine(0.03, 0.3);  // sharper than the 0.1 m wheel at its valleys
  const std::string first = terrain_violation(t);
  REQUIRE(first != "");
  CHECK(terrain_violation(t) == first);          // the kept answer for the same ground
  CHECK(terrain_violation(t, 0.05) == "");      // a smaller wheel fits the valleys
  t.terms[0].amplitude_m = 0.001;                // a gentler ground: valid now
  CHECK(terrain_violation(t) == "");
  t.terms[0].amplitude_m = 0.03;                 // back: rejected again, same text
  CHECK(terrain_violation(t) == first);
  t.terms.push_back(t.terms[0]);                 // two terms: twice the curvature, a new answer
  CHECK(terrain_violation(t) != "");
  CHECK(terrain_violation(t) != first);
}
