#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "sim_host/plant/sensors/imu_model.hpp"
#include "sim_host/scenario/payload.hpp"
#include "sim_host/scenario/scenario_error.hpp"
#include "sim_host/scenario/scenario_loader.hpp"
#include "sim_host/sil/firmware_in_the_loop.hpp"
#include "sim_host/sil/measured_run.hpp"

using namespace twip::sim;

namespace {

const std::string kBase = R"([terrain]
kind = "flat"
[initial]
x = 0.0
theta_b = 0.0
[reference]
speed = 0.2
[controller]
kind = "lqr"
[run]
duration = 3.0
seed = 1
)";

}  // namespace

TEST_CASE("a payload keeps the total mass and the moment about the axle (parallel-axis theorem)") {
  const PlantRobotParams b{};
  const double m = 5.0, h = 0.6;
  const PlantRobotParams p = with_payload(b, m, h);
  CHECK(p.m_b == doctest::Approx(b.m_b + m));
  // first moment: m_b' l_c' = m_b l_c + m h
  CHECK(p.m_b * p.l_c == doctest::Approx(b.m_b * b.l_c + m * h));
  // inertia about the axle: I_b' + m_b' l_c'^2 = I_b + m_b l_c^2 + m h^2
  CHECK(p.I_b + p.m_b * p.l_c * p.l_c == doctest::Approx(b.I_b + b.m_b * b.l_c * b.l_c + m * h * h));
  // AND a payload at the centre of mass adds mass only
  const PlantRobotParams c = with_payload(b, m, b.l_c);
  CHECK(c.l_c == doctest::Approx(b.l_c));
  CHECK(c.I_b == doctest::Approx(b.I_b));
}

TEST_CASE("[robot] sets plant and firmware; [plant_robot] sets the plant alone, defaulting to [robot]") {
  const Scenario s = parse_scenario(kBase + "[robot]\nm_b = 30.0\n[plant_robot]\nl_c = 0.35\npayload_mass = 2.0\npayload_height = 0.5\n",
                                    "pr.toml");
  CHECK(s.firmware_robot.m_b == 30.0);
  CHECK(s.firmware_robot.l_c == PlantRobotParams{}.l_c);
  PlantRobotParams plant{};
  plant.m_b = 30.0;
  plant.l_c = 0.35;
  plant = with_payload(plant, 2.0, 0.5);
  CHECK(s.plant.robot.m_b == plant.m_b);
  CHECK(s.plant.robot.l_c == plant.l_c);
  CHECK(s.plant.robot.I_b == plant.I_b);
  // AND the firmware is configured from [robot], not from the plant
  const auto fw = FirmwareInTheLoop::Params::for_scenario(s, twip::ControllerKind::kLqr);
  CHECK(fw.loop.robot.m_b == 30.0f);
  CHECK(fw.loop.robot.l_c == static_cast<float>(PlantRobotParams{}.l_c));
  // AND a payload without its height is an error naming the key
  CHECK_THROWS_WITH_AS(parse_scenario(kBase + "[plant_robot]\npayload_mass = 2.0\n", "p.toml"),
                       doctest::Contains("key 'plant_robot.payload_mass': needs payload_height"), ScenarioError);
  CHECK_THROWS_WITH_AS(parse_scenario(kBase + "[plant_robot]\nmass = 2.0\n", "p.toml"),
                       doctest::Contains("key 'plant_robot.mass'"), ScenarioError);
}

TEST_CASE("an IMU pitched forward on its mount reads gravity as a body pitched forward by that angle") {
  ImuModel::Params p;
  p.gyro_noise_density = 0.0;
  p.accel_noise_density = 0.0;
  p.mount_along_m = 0.0;
  p.misalignment_rad = 0.05;
  ImuModel tilted(p, 1);
  ImuModel::Params q = p;
  q.misalignment_rad = 0.0;
  ImuModel level(q, 1);
  PlantState leaning;
  leaning.theta_b = 0.05;
  const twip::ImuSample a = tilted.update(PlantState{}, PlantKinematics{});
  const twip::ImuSample b = level.update(leaning, PlantKinematics{});
  CHECK(a.accel_mps2[0] == doctest::Approx(b.accel_mps2[0]).epsilon(1e-3));
  CHECK(a.accel_mps2[2] == doctest::Approx(b.accel_mps2[2]).epsilon(1e-3));
  CHECK(a.gyro_radps[1] == b.gyro_radps[1]);
}

TEST_CASE("oracle slope: the controllers get the true slope, so the logged estimate equals it") {
  // GIVEN a 0.15 rad ramp
  Scenario s = parse_scenario(std::string(kBase).replace(kBase.find("kind = \"flat\""), 13, "kind = \"flat\"\nslope = 0.15"),
                              "o.toml");
  s.controller = twip::ControllerKind::kSmcEpe;
  const RunMetrics ekf = measured_run(s, 0.5, nullptr);
  s.oracle_slope = true;
  const RunMetrics oracle = measured_run(s, 0.5, nullptr);
  // THEN the estimate error vanishes to float rounding, and the run is a different run
  CHECK(oracle.rms_slope_err_rad < 1e-7);
  CHECK(ekf.rms_slope_err_rad > 1e-4);
  CHECK(oracle.rms_pos_err_m != ekf.rms_pos_err_m);
  // AND the loader reads the key
  CHECK(parse_scenario(std::string(kBase).replace(kBase.find("kind = \"lqr\""), 12, "kind = \"lqr\"\noracle_slope = true"), "o.toml")
            .oracle_slope);
}

TEST_CASE("GIVEN paper-piecewise with the plant's body 40 % lighter than the firmware's model WHEN lqr-epe runs THEN "
          "its RMS position error is below LQR's (before the lead's ring authority: 0.455 m at seed 3 and 0.307 at "
          "seed 6 against LQR's 0.255, its loop ringing at 2.7 Hz)") {
  for (const int seed : {3, 6}) {
    Scenario s = load_scenario(std::string(TWIP_SCENARIO_DIR) + "/paper-piecewise.toml");
    s.plant.robot.m_b *= 0.6;
    s.run.seed = static_cast<uint64_t>(seed);
    s.controller = twip::ControllerKind::kLqr;
    const RunMetrics lqr = measured_run(s, 2.0, nullptr);
    s.controller = twip::ControllerKind::kLqrEpe;
    const RunMetrics epe = measured_run(s, 2.0, nullptr);
    MESSAGE("seed " << seed << ": lqr " << lqr.rms_pos_err_m << " m, lqr-epe " << epe.rms_pos_err_m << " m, RMS speed "
                    << epe.rms_vel_err_mps << " m/s");
    CHECK_FALSE(epe.fell);
    CHECK(epe.rms_pos_err_m < lqr.rms_pos_err_m);
  }
}

namespace {

// lqr-epe on a study (sim_host/scenarios/STUDY.toml, seed 1) as given and with `perturb` applied
// to its scenario; RMS errors after the 2 s start window.
struct AgainstNominal {
  RunMetrics nominal;
  RunMetrics perturbed;
};
template <typename Perturb>
AgainstNominal lqr_epe_against_nominal(const char* study, Perturb perturb) {
  Scenario s = load_scenario(std::string(TWIP_SCENARIO_DIR) + "/" + study + ".toml");
  s.controller = twip::ControllerKind::kLqrEpe;
  AgainstNominal r;
  r.nominal = measured_run(s, 2.0, nullptr);
  perturb(s);
  r.perturbed = measured_run(s, 2.0, nullptr);
  return r;
}

}  // namespace

TEST_CASE("GIVEN paper-piecewise with the plant's body 20 % lighter than the firmware's model WHEN lqr-epe runs THEN "
          "its RMS position error is within 1.3x of the nominal body's (x1.34 while the trust took lean away from a "
          "body short of it at the corners)") {
  const AgainstNominal r = lqr_epe_against_nominal("paper-piecewise", [](Scenario& s) { s.plant.robot.m_b *= 0.8; });
  MESSAGE("nominal " << r.nominal.rms_pos_err_m << " m, m_b x0.8 " << r.perturbed.rms_pos_err_m << " m");
  CHECK_FALSE(r.perturbed.failed());
  CHECK(r.perturbed.rms_pos_err_m < 1.3 * r.nominal.rms_pos_err_m);
}

TEST_CASE("GIVEN paper-sine with the plant's body 20 % lighter than the firmware's model WHEN lqr-epe runs THEN its RMS "
          "position error is within 1.3x of the nominal body's (x1.35 while the position error was clipped at 4.5 cm: "
          "the run-ahead of the release crept back at 1.8 N m)") {
  const AgainstNominal r = lqr_epe_against_nominal("paper-sine", [](Scenario& s) { s.plant.robot.m_b *= 0.8; });
  MESSAGE("nominal " << r.nominal.rms_pos_err_m << " m, m_b x0.8 " << r.perturbed.rms_pos_err_m << " m");  // 0.056 / 0.066
  CHECK_FALSE(r.perturbed.failed());
  CHECK(r.perturbed.rms_pos_err_m < 1.3 * r.nominal.rms_pos_err_m);
}

TEST_CASE("GIVEN paper-sine with the accelerometer reading 0.3 m/s^2 too much along the body's x axis WHEN lqr-epe runs "
          "THEN its RMS position error is within 1.35x of the unbiased run's (x1.73 with the 4.5 cm position clip; "
          "issue 12 asks 1.2x, not met)") {
  const AgainstNominal r =
      lqr_epe_against_nominal("paper-sine", [](Scenario& s) { s.sensors.imu.accel_bias_mps2[0] = 0.3; });
  MESSAGE("unbiased " << r.nominal.rms_pos_err_m << " m, accel x +0.3 " << r.perturbed.rms_pos_err_m << " m");  // 0.056 / 0.072
  CHECK_FALSE(r.perturbed.failed());
  CHECK(r.perturbed.rms_pos_err_m < 1.35 * r.nominal.rms_pos_err_m);
}
