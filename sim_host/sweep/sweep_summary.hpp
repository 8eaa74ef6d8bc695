#pragma once
// What a sweep says per controller (sweep.json, report.md):
//   failure  fell, ran away or left the checked ground (RunFailureMonitor); a failed run is
//            no upright run whatever its errors were.
//   percentiles (nearest rank) of the RMS position/velocity error over ALL runs, a failed
//            run ranking worst (+inf: a percentile that lands on one reads "failed", null in
//            JSON), and over the upright runs alone.
//   envelope the worst the upright runs got: max RMS and max position error, max velocity
//            error, max tilt (a bound on what the controller did when it did not fail)
//   failure-free range per declared perturbation: the drawn values [lo, hi] around the
//            nominal value with no failed run of this controller in between (the nearest
//            failures on either side bound it); the whole drawn range when none failed. A
//            marginal view: the other perturbations vary meanwhile.
//   worst    up to kWorstRuns runs: failures first (earliest end first), then by RMS
//            position error.

#include <array>
#include <optional>
#include <vector>

#include "sim_host/sweep/sweep_run.hpp"

namespace twip::sim {

inline constexpr std::size_t kWorstRuns = 5;

struct Percentiles {
  double p50 = 0.0, p90 = 0.0, p95 = 0.0, max = 0.0;  // +inf: a failed run
};

struct Envelope {
  double rms_pos_err_m = 0.0, max_pos_err_m = 0.0, max_vel_err_mps = 0.0, max_abs_tilt_rad = 0.0;
};

struct ControllerSummary {
  ControllerKind controller = ControllerKind::kLqr;
  int runs = 0, fell = 0, ran_away = 0, left_ground = 0, stopped = 0, failed = 0;  // stopped: by the firmware, upright
  int away_speed = 0, away_velocity = 0, away_position = 0;  // ran_away by the limit that fired
  Envelope envelope{};
  Percentiles rms_pos_m, rms_vel_mps;           // all runs, failures worst
  Percentiles rms_pos_upright_m, max_tilt_upright_rad;
  std::array<std::optional<Range>, kPerturbationCount> failure_free{};
  std::vector<std::size_t> worst;               // indices into SweepResult::runs
};

std::vector<ControllerSummary> summarise_sweep(const SweepResult& result);

}  // namespace twip::sim
