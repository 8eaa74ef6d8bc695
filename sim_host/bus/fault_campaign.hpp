#pragma once
// A randomized fault campaign (README "Faults"): many short in-process runs of one scenario,
// each with a seeded random combination of [[fault]] entries, each classified as
//   balanced - no FAULT, no fall, no run-away to the end of the run;
//   stopped  - FAULT, the firmware never enabled torque again, and at the end the drivers
//              apply zero torque and are not in closed loop;
//   neither  - anything else (the case the campaign exists to find; the target is none).
// Run i draws from FaultDice(seed, i) alone, so a case is reproduced by its file.

#include <cstdint>
#include <string>
#include <vector>

#include "hal/types/control_output.hpp"
#include "sim_host/bus/bus_faults.hpp"
#include "sim_host/scenario/scenario.hpp"

namespace twip::sim {

struct CampaignSpec {
  int runs = 200;
  uint64_t seed = 1;
  int max_faults = 3;            // faults per run: 1..max_faults
  double window_s = 2.0;         // faults start within this many s after the release
  double max_duration_s = 0.3;   // longest fault (durations are log-uniform from 1 ms)
};

enum class CampaignOutcome : uint8_t { kBalanced, kStopped, kNeither };
const char* campaign_outcome_name(CampaignOutcome o);

struct CampaignCase {
  int index = 0;
  FaultSchedule faults;
  CampaignOutcome outcome = CampaignOutcome::kNeither;
  FaultCode fault = FaultCode::kNone;  // the firmware's first fault, if any
  int stop_ticks = -1;   // ticks from the first FAULT until the drivers stopped (-1: never)
  std::string note;      // why a case is `neither` (or the run's exception)
};

struct CampaignResult {
  std::vector<CampaignCase> cases;
  int count(CampaignOutcome o) const;
};

// The faults of run `index` (at most one encoder_wrap per wheel, as the loader demands).
FaultSchedule campaign_faults(const CampaignSpec& spec, int index);
// One run of `base` (its controller; lqr if none) with `faults`, classified.
CampaignCase run_campaign_case(const Scenario& base, const FaultSchedule& faults, int index);
CampaignResult run_campaign(const Scenario& base, const CampaignSpec& spec);

// The [[fault]] entries as TOML text (a case file is the scenario's text plus these).
std::string fault_schedule_toml(const FaultSchedule& faults);

}  // namespace twip::sim
