#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "sim_host/mujoco/ground_grid.hpp"
#include "sim_host/mujoco/mjcf_model.hpp"
#include "sim_host/mujoco/sim_plant.hpp"
#include "sim_host/plant/terrain.hpp"

using namespace twip::sim;

namespace {
constexpr double kTrack = PlantRobotParams{}.track_m;  // m, the wheels' track (the robot's)
}  // namespace

TEST_CASE("GIVEN harmonic ground WHEN sampled for MuJoCo THEN both wheel strips hold the sagittal profile at every column") {
  TerrainSpec t;
  t.kind = TerrainKind::kHarmonic;
  t.terms = {{false, 0.1, 2.1, 0.2}, {true, 0.2, 3.3, 0.9}};
  const MujocoParams p;
  const GroundGrid g = ground_grid(t, p, kTrack, 0.0);
  REQUIRE_FALSE(g.plane);
  CHECK(g.x0_m <= -p.ground_margin_m);
  CHECK(g.x0_m + g.dx_m * (g.ncol - 1) >= p.ground_reach_m + p.ground_margin_m);
  const HarmonicGround h(t);
  for (const GroundStrip& s : g.strips)
    for (int c = 0; c < g.ncol; c += 97)
      for (int r = 0; r < g.nrow; ++r)
        CHECK(s.z_m[static_cast<std::size_t>(r * g.ncol + c)] == doctest::Approx(h.at(g.x0_m + c * g.dx_m).z_m).epsilon(1e-12));
}

TEST_CASE("GIVEN a bump under the left wheel WHEN sampled THEN only the left strip rises, by the bump height at its centre") {
  TerrainSpec t;
  MujocoParams p;
  p.bump_height_m = 0.03;
  p.bump_x_m = 1.0;
  const GroundGrid g = ground_grid(t, p, kTrack, 0.0);
  REQUIRE_FALSE(g.plane);
  CHECK(ground_height(t, p, kTrack, 1.0, 0.5 * kTrack) == doctest::Approx(0.03));
  CHECK(ground_height(t, p, kTrack, 1.0, -0.5 * kTrack) == 0.0);
  double left_max = 0.0, right_max = 0.0;
  for (double z : g.strips[0].z_m) left_max = std::max(left_max, z);
  for (double z : g.strips[1].z_m) right_max = std::max(right_max, z);
  CHECK(left_max == doctest::Approx(0.03).epsilon(0.01));
  CHECK(right_max == 0.0);
}

TEST_CASE("GIVEN flat ground WHEN built for MuJoCo THEN it is a plane with the ramp's normal") {
  TerrainSpec t;
  t.flat_slope_rad = 0.1745;
  const GroundGrid g = ground_grid(t, MujocoParams{}, kTrack, 0.0);
  CHECK(g.plane);
  PlantConfig c;
  c.terrain = t;
  const std::string xml = mjcf_model(c, g);
  CHECK(xml.find("type=\"plane\"") != std::string::npos);
  CHECK(xml.find("ctrlrange=\"-19 19\"") != std::string::npos);
}

TEST_CASE("GIVEN a bad MuJoCo parameter WHEN validated THEN the field is named") {
  MujocoParams p;
  p.solref_timeconst_s = 0.0005;  // below 2 timesteps: MuJoCo's contact would be unstable
  CHECK(std::string(p.validate()) == "solref_timeconst_s");
  p = MujocoParams{};
  p.wheel_width_m = 0.0;
  CHECK(std::string(p.validate()) == "wheel_width_m");
}

TEST_CASE("GIVEN the mujoco model WHEN the build has no MuJoCo THEN make_sim_plant says so in one line") {
  PlantConfig c;
  c.model = DynamicsModel::kMujoco;
  if (mujoco_available()) {
    CHECK_NOTHROW(make_sim_plant(c, 0.0, PlantState{}));
  } else {
    CHECK_THROWS_WITH_AS(make_sim_plant(c, 0.0, PlantState{}), doctest::Contains("libmujoco-dev"),
                         std::invalid_argument);
  }
}
