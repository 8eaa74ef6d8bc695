#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "firmware/loop/sensor_scaling.hpp"
#include "sim_host/plant/sensors/sensor_suite.hpp"
#include "sim_host/plant/twip_plant.hpp"
#include "sim_host/tools/plant_convergence/study_setup.hpp"
#include "tests/plant/energy_drift.hpp"

using namespace twip::sim;
using twip::test::relative_energy_drift;

namespace {

double yaw_inertia(const PlantConfig& c, double theta_b) {
  const auto y = twip::YawTermsT<double>::from(c.robot);
  return y.j0 + y.j_pitch * std::sin(theta_b) * std::sin(theta_b);
}

}  // namespace

TEST_CASE("with yaw, the plant conserves energy with no input and no damping") {
  // GIVEN no damping and no torque, the body released at 0.3 rad while spinning at 1 rad/s
  PlantConfig c;
  c.robot.c_w = 0.0;
  const PlantState s0{0.0, 0.3, 0.0, 0.0, 0.0, 1.0};
  // THEN the energy, yaw kinetic energy included, drifts by less than 1e-6 of itself over
  // 10 s on level ground (the tolerance of the planar test)
  CHECK(relative_energy_drift(c, 0.0, s0, 10000) < 1e-6);
  // AND rolling and spinning over the paper's sine ground to integration accuracy
  c.terrain = study::paper_sine();
  CHECK(relative_energy_drift(c, 0.0, PlantState{0.0, 0.05, 0.6 / c.robot.r, 0.0, 0.0, 0.8}, 3000) <
        1e-8);
  // AND the yaw energy is far above that tolerance: leaving it out would fail the check
  TwipPlant p(c, 0.0, s0);
  CHECK(0.5 * yaw_inertia(c, 0.3) * 1.0 > 1e3 * 1e-6 * p.energy_j());
}

TEST_CASE("with no motor torque the yaw angular momentum J(theta_b) dpsi is conserved") {
  // GIVEN the body falling from 0.3 rad on level ground, spinning at 1 rad/s, no damping
  PlantConfig c;
  c.robot.c_w = 0.0;
  TwipPlant plant(c, 0.0, PlantState{0.0, 0.3, 0.0, 0.0, 0.0, 1.0});
  const double h0 = yaw_inertia(c, 0.3) * 1.0;
  double worst = 0.0;
  // WHEN it swings for 2 s
  for (int i = 0; i < 2000; ++i) {
    plant.step({0.0, 0.0});
    const PlantState& s = plant.state();
    worst = std::max(worst, std::fabs(yaw_inertia(c, s.theta_b) * s.dpsi - h0) / h0);
  }
  // THEN J dpsi holds to integration accuracy while dpsi itself changes with the pitch
  CHECK(worst < 1e-9);
  CHECK(std::fabs(plant.state().dpsi - 1.0) > 0.1);
}

TEST_CASE("the turn's centrifugal term enters the pitch and wheel rows as derived") {
  // GIVEN level ground, a body pitched 0.4 rad at rest, spinning at 1.5 rad/s
  PlantConfig c;
  const TwipPlant plant(c, 0.0, PlantState{});
  const auto t = twip::InertiaTermsT<double>::from(c.robot);
  const auto y = twip::YawTermsT<double>::from(c.robot);
  PlantState s{0.0, 0.4, 0.0, 0.0, 0.0, 0.0};
  const auto still = plant.accelerations(s, 0.0);
  s.dpsi = 1.5;
  const auto spinning = plant.accelerations(s, 0.0);
  // THEN the body row gains j_pitch sin cos dpsi^2 on its right side, which the mass matrix
  // [[m22, m12 C], [m12 C, m11]] spreads over both accelerations (C = cos th_b on level ground)
  const double q = y.j_pitch * std::sin(0.4) * std::cos(0.4) * 1.5 * 1.5;
  const double mc = t.m12 * std::cos(0.4);
  const double det = t.m11 * t.m22 - mc * mc;
  CHECK(spinning[1] - still[1] == doctest::Approx(t.m22 * q / det).epsilon(1e-9));
  CHECK(spinning[0] - still[0] == doctest::Approx(-mc * q / det).epsilon(1e-9));
  // AND it pulls the leaning body further out (the sign of the centrifugal force)
  CHECK(spinning[1] > still[1]);
}

TEST_CASE("a torque difference turns the robot at k (tau_R - tau_L) / J0, left positive") {
  // GIVEN an upright robot at rest on level ground, no damping
  PlantConfig c;
  c.robot.c_w = 0.0;
  TwipPlant plant(c, 0.0, PlantState{});
  const auto y = twip::YawTermsT<double>::from(c.robot);
  // WHEN the right motor pushes 1 N m forward and the left 1 N m back for 10 ms
  for (int i = 0; i < 10; ++i) plant.step({-1.0, 1.0});
  // THEN it turns left (counter-clockwise) with the predicted acceleration, and the planar
  // sum of zero leaves the pitch and the mean wheel at rest
  CHECK(plant.state().dpsi == doctest::Approx(y.k_track * 2.0 / y.j0 * 0.01).epsilon(1e-6));
  CHECK(plant.state().psi == doctest::Approx(0.5 * y.k_track * 2.0 / y.j0 * 0.01 * 0.01).epsilon(1e-6));
  CHECK(std::fabs(plant.state().theta_b) < 1e-12);
  CHECK(std::fabs(plant.state().dtheta_w) < 1e-12);
  CHECK(plant.applied_torque_nm()[0] == -1.0);
  CHECK(plant.applied_torque_nm()[1] == 1.0);
}

TEST_CASE("with equal motor torques and no yaw rate the sagittal model is bit for bit planar") {
  // GIVEN two plants on the paper's grounds whose yaw parameters differ (track, I_bz)
  for (const TerrainSpec& ground : {study::paper_sine(), study::paper_piecewise()}) {
    PlantConfig a;
    a.terrain = ground;
    a.motor.coulomb_nm = 0.3;  // the per-wheel friction split must not leak either
    PlantConfig b = a;
    b.robot.track_m = 0.8;
    b.robot.I_bz = 2.5;
    TwipPlant pa(a, 0.0, PlantState{0.0, 0.1, 2.0, 0.0});
    TwipPlant pb(b, 0.0, PlantState{0.0, 0.1, 2.0, 0.0});
    bool identical = true, no_yaw = true;
    // WHEN both get the same equal torques on both motors for 5 s
    for (int i = 0; i < 5000; ++i) {
      const double tau = 6.0 * std::sin(0.003 * i) + 2.0;
      pa.step({tau, tau});
      pb.step({tau, tau});
      const PlantState& x = pa.state();
      const PlantState& y = pb.state();
      identical = identical && x.theta_w == y.theta_w && x.theta_b == y.theta_b &&
                  x.dtheta_w == y.dtheta_w && x.dtheta_b == y.dtheta_b &&
                  pa.applied_torque_nm() == pb.applied_torque_nm() &&
                  pa.kinematics().x_m == pb.kinematics().x_m;
      no_yaw = no_yaw && x.psi == 0.0 && x.dpsi == 0.0 && pa.kinematics().plane_y_m == 0.0;
    }
    // THEN every sagittal number is the same double: the yaw terms add exact zeros
    CHECK(identical);
    CHECK(no_yaw);
    CHECK(pa.events().size() == pb.events().size());
  }
}

TEST_CASE("each wheel's encoder sees its own angle, and the gyro sees the yaw rate") {
  // GIVEN a plant state turned 0.5 rad and turning at 0.8 rad/s, body pitched 0.2 rad
  PlantConfig c;
  const TwipPlant plant(c, 0.0, PlantState{1.0, 0.2, 0.0, 0.0, 0.5, 0.8});
  const auto y = twip::YawTermsT<double>::from(c.robot);
  SensorSuite::Params p;
  p.imu.gyro_noise_density = 0.0;
  p.wheel.velocity_noise_radps = 0.0;
  SensorSuite sensors(p, 1);
  const twip::SensorFrame f = sensors.update(plant.state(), plant.kinematics());
  // THEN the right wheel leads the left by 2 k psi (in counts), its rate by 2 k dpsi
  const double per_rad = p.wheel.counts_per_rev / (2.0 * std::numbers::pi);
  CHECK(std::fabs((f.wheel[1].count - f.wheel[0].count) - 2.0 * y.k_track * 0.5 * per_rad) <= 1.0);
  CHECK(f.wheel[1].velocity_radps - f.wheel[0].velocity_radps ==
        doctest::Approx(2.0 * y.k_track * 0.8).epsilon(1e-6));
  // AND the body gyro reads the vertical rate on its pitched axes, to one LSB
  CHECK(std::fabs(f.imu.gyro_radps[2] - 0.8 * std::cos(0.2)) <= twip::kGyroLsbRadps);
  CHECK(std::fabs(f.imu.gyro_radps[0] + 0.8 * std::sin(0.2)) <= twip::kGyroLsbRadps);
}

TEST_CASE("the plane track follows the path along the heading") {
  // GIVEN a robot rolling straight ahead on level ground
  PlantConfig c;
  TwipPlant straight(c, 0.0, PlantState{0.0, 0.0, 1.0 / c.robot.r, 0.0});
  for (int i = 0; i < 500; ++i) straight.step({0.0, 0.0});
  // THEN its plane track is its path: x = r theta_w (to the trapezoid's accuracy), y = 0
  CHECK(straight.kinematics().plane_x_m == doctest::Approx(c.robot.r * straight.state().theta_w).epsilon(1e-6));
  CHECK(straight.kinematics().plane_y_m == 0.0);
  // AND one facing left (psi = pi/2) moves along +y
  TwipPlant left(c, 0.0, PlantState{0.0, 0.0, 1.0 / c.robot.r, 0.0, std::numbers::pi / 2, 0.0});
  for (int i = 0; i < 500; ++i) left.step({0.0, 0.0});
  CHECK(left.kinematics().plane_y_m == doctest::Approx(c.robot.r * left.state().theta_w).epsilon(1e-6));
  CHECK(std::fabs(left.kinematics().plane_x_m) < 1e-12);
}
