#include "sim_host/sweep/sweep_summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace twip::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Percentiles percentiles(std::vector<double> v) {
  Percentiles p;
  if (v.empty()) return p;
  std::sort(v.begin(), v.end());
  auto rank = [&](double q) {
    const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
    return v[std::clamp<std::size_t>(k, 1, v.size()) - 1];
  };
  p.p50 = rank(0.50);
  p.p90 = rank(0.90);
  p.p95 = rank(0.95);
  p.max = v.back();
  return p;
}

std::optional<Range> failure_free(const std::vector<const SweepRun*>& runs, std::size_t p) {
  const double nominal = perturbation_table()[p].nominal;
  double fail_below = -kInf, fail_above = kInf;
  for (const SweepRun* r : runs) {
    if (!r->failed()) continue;
    const double v = r->sweep_case->values[p];
    if (v < nominal) fail_below = std::max(fail_below, v);
    else fail_above = std::min(fail_above, v);
  }
  std::optional<Range> e;
  for (const SweepRun* r : runs) {
    const double v = r->sweep_case->values[p];
    if (!(v > fail_below && v < fail_above)) continue;
    if (!e) e = Range{v, v};
    e->lo = std::min(e->lo, v);
    e->hi = std::max(e->hi, v);
  }
  return e;
}

// Failures first, the earliest end first; then the largest RMS position error.
bool worse(const SweepRun& a, const SweepRun& b) {
  if (a.failed() != b.failed()) return a.failed();
  if (a.failed()) return a.metrics.duration_s < b.metrics.duration_s;
  return a.metrics.rms_pos_err_m > b.metrics.rms_pos_err_m;
}

}  // namespace

std::vector<ControllerSummary> summarise_sweep(const SweepResult& result) {
  std::vector<ControllerSummary> out;
  for (ControllerKind c : result.spec.controllers) {
    ControllerSummary s;
    s.controller = c;
    std::vector<const SweepRun*> runs;
    std::vector<std::size_t> index;
    for (std::size_t j = 0; j < result.runs.size(); ++j)
      if (result.runs[j].controller == c) {
        runs.push_back(&result.runs[j]);
        index.push_back(j);
      }
    std::vector<double> pos, vel, pos_up, tilt_up;
    for (const SweepRun* r : runs) {
      const RunMetrics& m = r->metrics;
      ++s.runs;
      s.fell += m.fell;
      s.ran_away += m.ran_away;
      s.left_ground += m.left_ground;
      s.stopped += m.stopped && !m.fell && !m.ran_away && !m.left_ground;
      s.failed += r->failed();
      pos.push_back(r->failed() ? kInf : m.rms_pos_err_m);
      vel.push_back(r->failed() ? kInf : m.rms_vel_err_mps);
      const std::string cause = m.ran_away_cause;
      s.away_speed += cause == "speed";
      s.away_velocity += cause == "velocity-error";
      s.away_position += cause == "position-error";
      if (!r->failed()) {
        pos_up.push_back(m.rms_pos_err_m);
        tilt_up.push_back(m.max_abs_tilt_rad);
        Envelope& e = s.envelope;
        e.rms_pos_err_m = std::max(e.rms_pos_err_m, m.rms_pos_err_m);
        e.max_pos_err_m = std::max(e.max_pos_err_m, m.max_pos_err_m);
        e.max_vel_err_mps = std::max(e.max_vel_err_mps, m.max_vel_err_mps);
        e.max_abs_tilt_rad = std::max(e.max_abs_tilt_rad, m.max_abs_tilt_rad);
      }
    }
    s.rms_pos_m = percentiles(pos);
    s.rms_vel_mps = percentiles(vel);
    s.rms_pos_upright_m = percentiles(pos_up);
    s.max_tilt_upright_rad = percentiles(tilt_up);
    for (std::size_t p = 0; p < kPerturbationCount; ++p)
      if (result.spec.ranges[p]) s.failure_free[p] = failure_free(runs, p);
    std::vector<std::size_t> order(runs.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return worse(*runs[a], *runs[b]); });
    for (std::size_t k = 0; k < std::min(kWorstRuns, order.size()); ++k) s.worst.push_back(index[order[k]]);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace twip::sim
