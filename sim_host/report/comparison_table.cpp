#include "sim_host/report/comparison_table.hpp"

#include <cstdio>

namespace twip::sim {

namespace {

constexpr double kDegPerRad = 57.29577951308232;

struct Cells {
  char text[12][24];
};

Cells cells(const RunMetrics& m) {
  Cells c{};
  // A run away, off the checked ground or stopped by the firmware is no upright run either (metrics.hpp).
  std::snprintf(c.text[0], sizeof c.text[0], "%s",
                m.fell          ? "FELL"
                : m.left_ground ? "LEFT-GROUND"
                : m.ran_away    ? "RAN-AWAY"
                : m.stopped     ? "STOPPED"
                                : "no");
  std::snprintf(c.text[1], sizeof c.text[1], "%.1f", m.duration_s);
  std::snprintf(c.text[2], sizeof c.text[2], "%.4f", m.rms_pos_err_m);
  std::snprintf(c.text[3], sizeof c.text[3], "%.4f", m.max_pos_err_m);
  std::snprintf(c.text[4], sizeof c.text[4], "%.4f", m.rms_vel_err_mps);
  std::snprintf(c.text[5], sizeof c.text[5], "%.4f", m.max_vel_err_mps);
  std::snprintf(c.text[6], sizeof c.text[6], "%.2f", m.max_abs_tilt_rad * kDegPerRad);
  std::snprintf(c.text[7], sizeof c.text[7], "%.2f", m.rms_torque_nm);
  std::snprintf(c.text[8], sizeof c.text[8], "%.1f", m.torque_tv_nmps);
  std::snprintf(c.text[9], sizeof c.text[9], "%.4f", m.sat_fraction);
  std::snprintf(c.text[10], sizeof c.text[10], "%.3f", m.rms_slope_err_rad * kDegPerRad);
  return c;
}

constexpr const char* kHeads[] = {"fell", "t_s", "rms_pos_m", "max_pos_m", "rms_vel_mps", "max_vel_mps",
                                  "max_tilt_deg", "rms_tau_Nm", "tau_tv_Nm/s", "sat_frac", "rms_slope_deg"};

}  // namespace

std::string comparison_text(const std::vector<RunMetrics>& runs) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-16s %-13s", "scenario", "controller");
  out += line;
  for (const char* h : kHeads) {
    std::snprintf(line, sizeof line, " %12s", h);
    out += line;
  }
  out += "\n";
  std::string last;
  for (const RunMetrics& m : runs) {
    if (!last.empty() && m.scenario != last) out += "\n";
    last = m.scenario;
    const Cells c = cells(m);
    std::snprintf(line, sizeof line, "%-16s %-13s", m.scenario.c_str(), m.controller.c_str());
    out += line;
    for (int i = 0; i < 11; ++i) {
      std::snprintf(line, sizeof line, " %12s", c.text[i]);
      out += line;
    }
    out += "\n";
  }
  return out;
}

std::string comparison_markdown(const std::vector<RunMetrics>& runs) {
  std::string out = "| scenario | controller |";
  for (const char* h : kHeads) out += std::string(" ") + h + " |";
  out += "\n|---|---|";
  for (std::size_t i = 0; i < sizeof kHeads / sizeof kHeads[0]; ++i) out += "---:|";
  out += "\n";
  for (const RunMetrics& m : runs) {
    const Cells c = cells(m);
    out += "| " + m.scenario + " | " + m.controller + " |";
    for (int i = 0; i < 11; ++i) out += std::string(" ") + c.text[i] + " |";
    out += "\n";
  }
  return out;
}

}  // namespace twip::sim
