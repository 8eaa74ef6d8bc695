#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "sim_host/plant/twip_plant.hpp"
#include "sim_host/tools/plant_convergence/study_setup.hpp"
#include "tests/plant/energy_drift.hpp"

using namespace twip::sim;
using twip::test::relative_energy_drift;

TEST_CASE("plant conserves energy with no torque and no damping on flat ground") {
  // GIVEN level ground, c_w = 0, tau = 0 and the body released at theta_b = 0.3 rad
  PlantConfig c;
  c.robot.c_w = 0.0;
  // WHEN it falls and swings for 10 s with the default substeps
  // THEN the total energy drifts by less than 1e-6 of itself (issue 2)
  CHECK(relative_energy_drift(c, 0.0, PlantState{0.0, 0.3, 0.0, 0.0}, 10000) < 1e-6);
}

TEST_CASE("the curvature term makes the terrain model conservative on the paper's sine ground") {
  // GIVEN the paper's sinusoidal ground, no damping, no torque, the robot rolling at 0.6 m/s
  PlantConfig c;
  c.robot.c_w = 0.0;
  c.terrain = study::paper_sine();
  const PlantState s0{0.0, 0.05, 0.6 / c.robot.r, 0.0};
  // THEN energy is conserved to integration accuracy (a wrong curvature term breaks this)
  CHECK(relative_energy_drift(c, 0.0, s0, 3000) < 1e-8);
  // AND the paper's model, which drops that term, does not conserve it
  c.model = DynamicsModel::kPaper;
  CHECK(relative_energy_drift(c, 0.0, s0, 3000) > 1e-4);
}

TEST_CASE("pivoting over a convex corner conserves energy") {
  // GIVEN a hill top: level, then down 15 deg; no damping, no torque, rolling at 0.5 m/s
  PlantConfig c;
  c.robot.c_w = 0.0;
  c.terrain.kind = TerrainKind::kPiecewise;
  c.terrain.points = {{-5.0, 0.0}, {1.0, 0.0}, {6.0, -5.0 * std::tan(0.2618)}};
  // THEN the arc of radius r about the corner (and the switches on and off it) cost no energy
  CHECK(relative_energy_drift(c, 0.9, PlantState{0.0, 0.0, 0.5 / c.robot.r, 0.0}, 500) < 1e-9);
}
