#include <doctest/doctest.h>

#include "sim_host/mujoco/passive_release.hpp"

using namespace twip::sim;

namespace {

PlantConfig mujoco(double slope_rad = 0.0, double timestep_s = MujocoParams{}.timestep_s) {
  PlantConfig c;
  c.model = DynamicsModel::kMujoco;
  c.terrain.flat_slope_rad = slope_rad;
  c.mujoco.timestep_s = timestep_s;
  return c;
}

PlantConfig planar(double slope_rad = 0.0) {
  PlantConfig c;
  c.terrain.flat_slope_rad = slope_rad;
  return c;
}

constexpr double kRamp = 0.17453292519943295;  // 10 deg
const PlantState kTilt{0.0, 0.05, 0.0, 0.0};

}  // namespace

// The tolerance, 3 mrad in pitch and 6 mrad in wheel angle over the whole fall (to 1.2 rad),
// is 3x the measured difference: MuJoCo's semi-implicit Euler at 0.5 ms is first order, and
// the difference halves with its timestep (the next test), so it is integration error, not
// a different model; the rest is the sub-millimetre contact penetration.
TEST_CASE("GIVEN zero torque WHEN released from a tilt on flat ground and on a 10 deg ramp THEN MuJoCo falls like the planar plant") {
  for (double slope : {0.0, kRamp}) {
    CAPTURE(slope);
    const PlantComparison c = compare_plants(planar(slope), mujoco(slope), 0.0, kTilt, 1000);
    CHECK(c.end_theta_b_a_rad > 1.1);  // it did fall: the comparison covers the whole fall
    CHECK(c.max_dtheta_b_rad < 3e-3);
    CHECK(c.max_dtheta_w_rad < 6e-3);
  }
}

TEST_CASE("GIVEN the MuJoCo plant WHEN its timestep is halved THEN a fall changes by less than 1 mrad and the planar difference shrinks") {
  for (double slope : {0.0, kRamp}) {
    CAPTURE(slope);
    const PlantComparison halving = compare_plants(mujoco(slope), mujoco(slope, 0.00025), 0.0, kTilt, 1000);
    CHECK(halving.max_dtheta_b_rad < 1e-3);
    CHECK(halving.max_dtheta_w_rad < 2e-3);
    const double full = compare_plants(planar(slope), mujoco(slope), 0.0, kTilt, 1000).max_dtheta_b_rad;
    const double half = compare_plants(planar(slope), mujoco(slope, 0.00025), 0.0, kTilt, 1000).max_dtheta_b_rad;
    CHECK(half < 0.75 * full);
  }
}
