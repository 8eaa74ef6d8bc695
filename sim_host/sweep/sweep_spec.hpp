#pragma once
// A robustness sweep file (`twip-sim sweep FILE.toml`; the shipped example and every key:
// sim_host/scenarios/sweeps/robustness.toml). Read as strictly as a scenario: unknown keys,
// wrong types and bad ranges are a ScenarioError "FILE:LINE: key 'table.key': reason".

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim_host/bus/fault_campaign.hpp"
#include "sim_host/scenario/scenario.hpp"
#include "sim_host/sweep/perturbation.hpp"

namespace twip::sim {

struct Range {
  double lo = 0.0;
  double hi = 0.0;
};

struct SweepSpec {
  std::string path;                 // the file as given
  int cases = 100;                  // [sweep] cases: random grounds, each run by every controller
  uint64_t seed = 1;                // [sweep] seed: every case's draws derive from it and its index
  double duration_s = 30.0;         // [sweep] duration, s per run
  double theta_b_rad = 0.0;         // [sweep] theta_b, release tilt
  std::vector<ControllerKind> controllers;  // [sweep] controllers (default: every kind of the table)
  bool oracle_slope = false;        // [sweep] oracle_slope: every case's controllers get the true slope

  // [ground]: each case draws one of `kinds` with equal odds.
  bool harmonic = true;
  bool piecewise = true;
  double alpha_max_rad = TerrainSpec{}.alpha_max_rad;  // the loader's bound (eq 12/13)
  int terms_min = 1, terms_max = 3;          // [ground.harmonic] terms = [min, max]
  Range amplitude{0.02, 0.15};               // m
  Range wavelength{1.5, 6.0};                // m
  Range segment_length{1.0, 4.0};            // [ground.piecewise] m of x per segment
  Range slope{-0.3, 0.3};                    // rad per segment

  // [perturbations]: unset = nominal (perturbation.hpp), else drawn uniformly in [lo, hi].
  std::array<std::optional<Range>, kPerturbationCount> ranges{};

  // [faults]: when set, every case also gets the fault campaign's random [[fault]] entries
  // (campaign_faults with this seed = [sweep] seed, drawn by case index): max_faults,
  // window (s after the release the faults start in), max_duration (s). A run whose
  // firmware FAULTs stops its torque and counts as a fall here; `twip-sim faults` is the
  // tool that tells a FAULT from a robot that neither balanced nor stopped.
  std::optional<CampaignSpec> faults;
};

SweepSpec parse_sweep_spec(std::string_view text, const std::string& file);
SweepSpec load_sweep_spec(const std::string& path);

}  // namespace twip::sim
