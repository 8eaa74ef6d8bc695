#pragma once
// After a study: the plots (sim_host/report/plots.py under Debian's /usr/bin/python3, which
// has python3-matplotlib; a `python3` on PATH may not) and out/report.md.

#include <string>
#include <vector>

#include "sim_host/report/metrics.hpp"

namespace twip::sim {

struct PlotOutcome {
  bool made = false;
  std::string note;  // one line: why there are no plots and how to get them, or empty
};

// Runs the plot script on `out_dir` when /usr/bin/python3 can import matplotlib.
PlotOutcome make_plots(const std::string& out_dir);

// Runs sim_host/report/animate.py: the run log `csv` as the GIF `gif` at `fps` frames per
// simulated second. made = false with a one-line note when it cannot.
PlotOutcome make_animation(const std::string& csv, const std::string& gif, double fps);

struct ReportContext {
  std::string command;          // the command line that produced the study
  double start_window_s = 2.0;
  double planar_budget_nm = 38.0;
  bool plots = false;           // PNGs exist under <scenario>/
  std::vector<std::string> animations;  // GIFs made, relative to the report (<scenario>/<controller>.gif)
};

std::string report_markdown(const std::vector<RunMetrics>& runs, const ReportContext& ctx);
// Throws std::runtime_error naming the path on failure.
void write_report(const std::string& out_dir, const std::vector<RunMetrics>& runs, const ReportContext& ctx);

}  // namespace twip::sim
