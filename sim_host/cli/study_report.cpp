#include "sim_host/cli/study_report.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "sim_host/report/comparison_table.hpp"
#include "sim_host/report/study_reading.hpp"

namespace twip::sim {

namespace {

constexpr const char* kPython = "/usr/bin/python3";

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

PlotOutcome make_plots(const std::string& out_dir) {
  PlotOutcome o;
  const std::string probe = std::string(kPython) + " -c 'import matplotlib' >/dev/null 2>&1";
  if (!std::filesystem::exists(kPython) || std::system(probe.c_str()) != 0) {
    o.note = "no plots: /usr/bin/python3 cannot import matplotlib (apt-get install python3-matplotlib)";
    return o;
  }
  const std::string cmd = std::string(kPython) + " " + quoted(TWIP_PLOTS_SCRIPT) + " " + quoted(out_dir);
  if (std::system(cmd.c_str()) != 0) {
    o.note = "no plots: " + std::string(TWIP_PLOTS_SCRIPT) + " failed (its message is above)";
    return o;
  }
  o.made = true;
  return o;
}

PlotOutcome make_animation(const std::string& csv, const std::string& gif, double fps) {
  PlotOutcome o;
  const std::string probe = std::string(kPython) + " -c 'import matplotlib, PIL' >/dev/null 2>&1";
  if (!std::filesystem::exists(kPython) || std::system(probe.c_str()) != 0) {
    o.note = "no animation: /usr/bin/python3 cannot import matplotlib and PIL (apt-get install python3-matplotlib python3-pil)";
    return o;
  }
  const std::string cmd = std::string(kPython) + " " + quoted(TWIP_ANIMATE_SCRIPT) + " " + quoted(csv) +
                          " --out " + quoted(gif) + " --fps " + std::to_string(fps) + " >/dev/null";
  if (std::system(cmd.c_str()) != 0) {
    o.note = "no animation: " + std::string(TWIP_ANIMATE_SCRIPT) + " failed on " + csv + " (its message is above)";
    return o;
  }
  o.made = true;
  return o;
}

std::string report_markdown(const std::vector<RunMetrics>& runs, const ReportContext& ctx) {
  char line[512];
  std::string out = "# twip-sim study\n\n";
  out += "Produced by `" + ctx.command + "`. Every run has the firmware's `ControlLoop` in the loop "
         "(float, 1 kHz), fed by the plant's sensor models through the motor drivers' CAN "
         "conversions; the plant is the terrain model of `sim_host/plant` (RK4, 1 ms).\n\n";
  std::snprintf(line, sizeof line,
                "Torque budget: %.1f N m planar (%.2f N m per motor). Tracking metrics exclude the first "
                "%.1f s after release (the catch from the release tilt and the reference's start ramp); "
                "`max_tilt_deg` covers the whole run. Position error is p - p_ref with p = r theta_w "
                "(true path position); torque is the applied planar torque; `tau_tv` is sum |d tau| per "
                "second; `sat_frac` the fraction of ticks at the planar budget.\n\n",
                ctx.planar_budget_nm, 0.5 * ctx.planar_budget_nm, ctx.start_window_s);
  out += line;
  out += "## Comparison\n\n" + comparison_markdown(runs) + "\n";
  out += "## Reading\n\n" + study_reading(runs);
  if (!ctx.animations.empty()) {
    out += "## Animations\n\n`twip-sim animate RUN.csv` draws any run log the same way.\n\n";
    for (const std::string& a : ctx.animations) out += "![" + a + "](" + a + ")\n";
    out += "\n";
  }
  out += "## Plots\n\n";
  if (!ctx.plots) {
    out += "None were made: `/usr/bin/python3` with `python3-matplotlib` is needed "
           "(`apt-get install python3-matplotlib`), then run `twip-sim` again.\n";
    return out;
  }
  std::string last;
  for (const RunMetrics& m : runs) {
    if (m.scenario == last) continue;
    last = m.scenario;
    out += "### " + m.scenario + "\n\n";
    for (const char* p : {"position", "velocity", "torque", "terrain", "slope"})
      out += "![" + m.scenario + " " + p + "](" + m.scenario + "/" + p + ".png)\n";
    out += "\n";
  }
  return out;
}

void write_report(const std::string& out_dir, const std::vector<RunMetrics>& runs, const ReportContext& ctx) {
  const std::string path = (std::filesystem::path(out_dir) / "report.md").string();
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  f << report_markdown(runs, ctx);
  f.close();
  if (!f) throw std::runtime_error(path + ": write failed");
}

}  // namespace twip::sim
