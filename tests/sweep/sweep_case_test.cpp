#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "sim_host/plant/terrain.hpp"
#include "sim_host/scenario/payload.hpp"
#include "sim_host/scenario/scenario_loader.hpp"
#include "sim_host/sweep/sweep_case.hpp"
#include "sim_host/sweep/sweep_spec.hpp"
#include "sweep_files.hpp"

using namespace twip::sim;
using twip::test::kSmallSweep;
using twip::test::sweep_scratch;

namespace {

double at(const PerturbationValues& v, Perturbation p) { return v[static_cast<std::size_t>(p)]; }

}  // namespace

TEST_CASE("every drawn perturbation lies in its declared range; undeclared ones stay nominal") {
  // GIVEN a sweep that declares every perturbation, and one that declares only the speed
  const SweepSpec all = parse_sweep_spec(kSmallSweep, "small.toml");
  SweepSpec speed_only = all;
  for (std::size_t p = 0; p < kPerturbationCount; ++p)
    if (p != static_cast<std::size_t>(Perturbation::kSpeed)) speed_only.ranges[p].reset();
  for (int i = 0; i < 40; ++i) {
    const SweepCase c = make_sweep_case(all, i, (sweep_scratch() / "c.toml").string());
    const SweepCase n = make_sweep_case(speed_only, i, (sweep_scratch() / "n.toml").string());
    for (std::size_t p = 0; p < kPerturbationCount; ++p) {
      INFO("case " << i << " " << perturbation_table()[p].column << " = " << c.values[p]);
      CHECK(c.values[p] >= all.ranges[p]->lo);
      CHECK(c.values[p] <= all.ranges[p]->hi);
      if (perturbation_table()[p].integer) CHECK(c.values[p] == std::floor(c.values[p]));
      if (p != static_cast<std::size_t>(Perturbation::kSpeed)) CHECK(n.values[p] == perturbation_table()[p].nominal);
    }
    // AND a perturbation's draw does not depend on which others are declared
    CHECK(n.values[static_cast<std::size_t>(Perturbation::kSpeed)] ==
          c.values[static_cast<std::size_t>(Perturbation::kSpeed)]);
  }
}

TEST_CASE("a case's scenario is its file: plant-only robot, nominal firmware robot, sensors and motors as drawn") {
  const SweepSpec spec = parse_sweep_spec(kSmallSweep, "small.toml");
  const std::string path = (sweep_scratch() / "case-0003.toml").string();
  const SweepCase c = make_sweep_case(spec, 3, path);
  // WHEN the case's text is loaded as a scenario file
  { std::ofstream(path) << c.toml; }
  const Scenario s = load_scenario(path);
  const PerturbationValues& v = c.values;
  const PlantRobotParams nominal{};
  // THEN the firmware is told the nominal robot and the plant is the perturbed one
  CHECK(s.firmware_robot.m_b == nominal.m_b);
  CHECK(s.firmware_robot.l_c == nominal.l_c);
  PlantRobotParams plant = nominal;
  plant.m_b *= at(v, Perturbation::kMb);
  plant.l_c *= at(v, Perturbation::kLc);
  plant.I_b *= at(v, Perturbation::kIb);
  plant.c_w *= at(v, Perturbation::kCw);
  plant.r *= at(v, Perturbation::kR);
  plant = with_payload(plant, at(v, Perturbation::kPayloadMass), at(v, Perturbation::kPayloadHeight));
  CHECK(s.plant.robot.m_b == plant.m_b);
  CHECK(s.plant.robot.l_c == plant.l_c);
  CHECK(s.plant.robot.I_b == plant.I_b);
  CHECK(s.plant.robot.r == plant.r);
  CHECK(s.plant.robot.c_w == plant.c_w);
  // AND sensors, motors and reference carry the drawn values exactly
  CHECK(s.sensors.imu.gyro_bias_radps[1] == at(v, Perturbation::kGyroBiasY));
  CHECK(s.sensors.imu.accel_bias_mps2[2] == at(v, Perturbation::kAccelBiasZ));
  CHECK(s.sensors.imu.misalignment_rad == at(v, Perturbation::kMisalignment));
  CHECK(s.sensors.imu.latency_ticks == static_cast<int>(at(v, Perturbation::kLatency)));
  CHECK(s.sensors.imu.gyro_noise_density == doctest::Approx(ImuModel::Params{}.gyro_noise_density * at(v, Perturbation::kNoise)));
  CHECK(s.plant.motor.lag_tau_s == at(v, Perturbation::kMotorLag));
  CHECK(s.plant.motor.coulomb_nm == at(v, Perturbation::kCoulomb));
  CHECK(s.plant.motor.torque_limit_nm == at(v, Perturbation::kTorqueLimit));
  CHECK(s.reference.speed_mps == at(v, Perturbation::kSpeed));
  // AND the ground passes the loader's own check for the plant's wheel
  CHECK(terrain_violation(s.plant.terrain, s.plant.robot.r).empty());
  CHECK(s.plant.terrain.kind == (std::string(c.ground) == "harmonic" ? TerrainKind::kHarmonic : TerrainKind::kPiecewise));
}

TEST_CASE("a case depends on the sweep seed and its index only") {
  const SweepSpec spec = parse_sweep_spec(kSmallSweep, "small.toml");
  SweepSpec other = spec;
  other.seed = spec.seed + 1;
  const std::string p = (sweep_scratch() / "x.toml").string();
  CHECK(make_sweep_case(spec, 5, p).toml == make_sweep_case(spec, 5, p).toml);
  CHECK(make_sweep_case(spec, 5, p).toml != make_sweep_case(spec, 4, p).toml);
  CHECK(make_sweep_case(spec, 5, p).toml != make_sweep_case(other, 5, p).toml);
}

TEST_CASE("grounds too steep for the loader are redrawn, and an impossible range is an error naming the sweep") {
  // GIVEN one harmonic term, always steeper than 35 deg (amplitude k = 0.5 * 2 pi / 1 = 3.1;
  // two such terms may cancel into a valid ground)
  SweepSpec spec = parse_sweep_spec(kSmallSweep, "steep.toml");
  spec.piecewise = false;
  spec.terms_min = spec.terms_max = 1;
  spec.amplitude = {0.5, 0.5};
  spec.wavelength = {1.0, 1.0};
  CHECK_THROWS_WITH_AS(make_sweep_case(spec, 0, (sweep_scratch() / "s.toml").string()),
                       doctest::Contains("steep.toml: key 'ground': case 0 found no ground"), ScenarioError);
  // AND with some terms flat enough, the accepted case needed more than one draw somewhere
  spec.terms_max = 2;
  spec.amplitude = {0.02, 0.4};
  spec.wavelength = {2.0, 4.0};
  int redrawn = 0;
  for (int i = 0; i < 20; ++i) {
    const SweepCase c = make_sweep_case(spec, i, (sweep_scratch() / "s.toml").string());
    CHECK(terrain_violation(c.scenario.plant.terrain, c.scenario.plant.robot.r).empty());
    redrawn += c.ground_draws > 1;
  }
  CHECK(redrawn > 0);
}

TEST_CASE("GIVEN a sweep with [faults] WHEN its cases are made THEN each carries the campaign's faults for its index, in its file") {
  const std::string text = std::string(kSmallSweep) + "\n[faults]\nmax_faults = 2\nwindow = 1.5\nmax_duration = 0.2\n";
  const SweepSpec spec = parse_sweep_spec(text, "faults.toml");
  REQUIRE(spec.faults.has_value());
  CHECK(spec.faults->seed == spec.seed);
  CHECK(spec.faults->max_faults == 2);
  const SweepSpec plain = parse_sweep_spec(kSmallSweep, "small.toml");
  CHECK_FALSE(plain.faults.has_value());
  for (int i = 0; i < 10; ++i) {
    const SweepCase c = make_sweep_case(spec, i, (sweep_scratch() / "f.toml").string());
    const FaultSchedule want = campaign_faults(*spec.faults, i);
    REQUIRE(c.scenario.faults.size() == want.size());
    CHECK(want.size() >= 1);
    CHECK(want.size() <= 2);
    for (std::size_t k = 0; k < want.size(); ++k) {
      CHECK(c.scenario.faults[k].kind == want[k].kind);
      CHECK(c.scenario.faults[k].time_s == want[k].time_s);
      CHECK(c.scenario.faults[k].time_s <= 1.5);
      CHECK(c.scenario.faults[k].duration_s <= 0.2);
    }
    CHECK(c.toml.find(fault_schedule_toml(want)) != std::string::npos);
    // AND the same case without [faults] is the same ground and perturbations, with no fault
    const SweepCase p = make_sweep_case(plain, i, (sweep_scratch() / "p.toml").string());
    CHECK(p.scenario.faults.empty());
    CHECK(p.values == c.values);
  }
}
