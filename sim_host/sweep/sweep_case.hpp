#pragma once
// One case of a sweep: a random ground and a draw of every perturbation, written as a
// scenario file (cases/case-NNNN.toml) and read back with the scenario loader, so the case
// that runs is the file a user re-runs with `twip-sim run`, and the loader's own checks
// (eq 12/13, the start on the ground) validate the ground: a rejected ground is redrawn.
//
// Reproducibility: case i draws from generators seeded by derive_seed(sweep seed, i), one
// stream per perturbation and one for the ground, so a case depends on the sweep seed and
// its index only (not on the thread that makes it, nor on the other ranges declared).

#include <string>

#include "sim_host/scenario/scenario.hpp"
#include "sim_host/sweep/perturbation.hpp"
#include "sim_host/sweep/sweep_spec.hpp"

namespace twip::sim {

struct SweepCase {
  int index = 0;
  const char* ground = "";    // "harmonic" | "piecewise"
  int ground_draws = 0;       // grounds drawn until the loader accepted one
  PerturbationValues values{};
  std::string toml;           // the scenario file's text
  Scenario scenario;          // parse_scenario(toml, path)
};

// Throws ScenarioError when no ground of the spec's ranges passes the loader in 1000 draws.
SweepCase make_sweep_case(const SweepSpec& spec, int index, const std::string& case_path);

}  // namespace twip::sim
