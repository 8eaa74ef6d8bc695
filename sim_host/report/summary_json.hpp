#pragma once
// out/summary.json: {"runs": [{...}]} with the keys of DESIGN.md section 5, in that order,
// then window_s (the measured time after the start window), then issue 12's ran_away,
// left_ground, stopped, slope_hold_max_s and slope_settle_max_s (null unless the ground is piecewise;
// metrics.hpp defines them), one run per line. Numbers are std::to_chars shortest round-trip
// form (the same bytes on every run). A run that ended inside the start window (window_s = 0)
// has its tracking metrics written as null: not measured. A non-finite tracking metric is
// never written: summary_json throws std::runtime_error naming the run and the key.

#include <string>
#include <vector>

#include "sim_host/report/metrics.hpp"

namespace twip::sim {

// JSON pieces shared with the sweep's outputs: a number in shortest round-trip form (null
// when not finite), a string with what JSON requires escaped.
void append_json_number(std::string& out, double v);
void append_json_string(std::string& out, const std::string& s);

std::string summary_json(const std::vector<RunMetrics>& runs);

// Writes summary_json(runs) to `path`; throws std::runtime_error naming the path on failure.
void write_summary_json(const std::string& path, const std::vector<RunMetrics>& runs);

}  // namespace twip::sim
