#include "sim_host/report/study_reading.hpp"

#include <algorithm>
#include <cstdio>

namespace twip::sim {

namespace {

constexpr double kDegPerRad = 57.29577951308232;

const RunMetrics* find(const std::vector<RunMetrics>& runs, const std::string& scenario, ControllerKind c) {
  for (const RunMetrics& m : runs)
    if (m.scenario == scenario && m.controller == controller_kind_name(c)) return &m;
  return nullptr;
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// "a (1.23 cm) < b (2.00 cm) < ..." best first; ties keep the run order.
std::string ranking(std::vector<const RunMetrics*> runs, double RunMetrics::*metric, double scale,
                    const char* unit) {
  std::stable_sort(runs.begin(), runs.end(),
                   [metric](const RunMetrics* a, const RunMetrics* b) { return a->*metric < b->*metric; });
  std::string out;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (i > 0) out += runs[i - 1]->*metric < runs[i]->*metric ? " < " : " = ";
    out += "`" + runs[i]->controller + "` " + fmt("%.3g", runs[i]->*metric * scale) + " " + unit;
  }
  return out;
}

std::string paper_order(const RunMetrics& lqr, const RunMetrics& smc, const RunMetrics& epe,
                        double RunMetrics::*metric, const char* what) {
  const bool holds = epe.*metric < smc.*metric && smc.*metric < lqr.*metric;
  std::string out = std::string("The paper's ordering on ") + what + " (SMC+EPE < SMC < LQR) ";
  if (holds) return out + "**holds**.";
  out += "**does not hold**: ";
  std::vector<std::string> notes;
  if (!(epe.*metric < smc.*metric)) notes.push_back("`smc-epe` is not below `smc`");
  if (!(smc.*metric < lqr.*metric)) notes.push_back("`smc` is not below `lqr`");
  if (!(epe.*metric < lqr.*metric)) notes.push_back("`smc-epe` is not below `lqr`");
  for (std::size_t i = 0; i < notes.size(); ++i) out += (i ? ", " : "") + notes[i];
  return out + ".";
}

}  // namespace

bool beats_all(const std::vector<RunMetrics>& runs, const std::string& scenario, ControllerKind controller,
               const std::vector<ControllerKind>& others) {
  const RunMetrics* me = find(runs, scenario, controller);
  if (!me || me->failed()) return false;
  for (const ControllerKind o : others) {
    const RunMetrics* m = find(runs, scenario, o);
    if (!m) return false;
    if (!(me->rms_pos_err_m < m->rms_pos_err_m) || !(me->rms_vel_err_mps < m->rms_vel_err_mps)) return false;
    if (o == ControllerKind::kSmcEpe && me->torque_tv_nmps > m->torque_tv_nmps) return false;
  }
  return true;
}

std::string study_reading(const std::vector<RunMetrics>& runs) {
  std::vector<std::string> scenarios;
  for (const RunMetrics& m : runs)
    if (std::find(scenarios.begin(), scenarios.end(), m.scenario) == scenarios.end()) scenarios.push_back(m.scenario);

  std::string out;
  for (const std::string& sc : scenarios) {
    std::vector<const RunMetrics*> here;
    for (const RunMetrics& m : runs)
      if (m.scenario == sc) here.push_back(&m);
    out += "### " + sc + "\n\n";

    std::string fell;
    for (const RunMetrics* m : here)
      if (m->fell) fell += (fell.empty() ? "" : ", ") + ("`" + m->controller + "` at t = " + fmt("%.2f", m->duration_s) + " s");
    out += fell.empty() ? "- No controller fell.\n" : "- Fell: " + fell + " (its metrics cover the run up to the fall).\n";
    std::string away;
    for (const RunMetrics* m : here)
      if (m->failed() && !m->fell)
        away += (away.empty() ? "`" : ", `") + m->controller + "` (" +
                (m->left_ground ? "left the checked ground at t = " + fmt("%.2f", m->duration_s) + " s"
                 : m->ran_away  ? std::string("ran away")
                                : std::string("stopped by the firmware")) + ")";
    if (!away.empty())
      out += "- Failed without falling: " + away +
             ": speed or tracking error beyond the runaway limits for 1 s, off the validated ground, or stopped by "
             "the firmware's runaway monitor (it could not follow and holds at rest); not an upright run.\n";
    out += "- RMS position error, best first: " + ranking(here, &RunMetrics::rms_pos_err_m, 100.0, "cm") + ".\n";
    out += "- RMS velocity error, best first: " + ranking(here, &RunMetrics::rms_vel_err_mps, 100.0, "cm/s") + ".\n";
    out += "- Torque variation (chattering), lowest first: " + ranking(here, &RunMetrics::torque_tv_nmps, 1.0, "N m/s") + ".\n";

    const RunMetrics* lqr = find(runs, sc, ControllerKind::kLqr);
    const RunMetrics* smc = find(runs, sc, ControllerKind::kSmc);
    const RunMetrics* epe = find(runs, sc, ControllerKind::kSmcEpe);
    const RunMetrics* lqr_epe = find(runs, sc, ControllerKind::kLqrEpe);
    if (lqr && smc && epe) {
      out += "- " + paper_order(*lqr, *smc, *epe, &RunMetrics::rms_pos_err_m, "RMS position error") + "\n";
      out += "- " + paper_order(*lqr, *smc, *epe, &RunMetrics::rms_vel_err_mps, "RMS velocity error") + "\n";
    }
    if (lqr_epe && lqr && lqr->rms_pos_err_m > 0.0 && lqr->rms_vel_err_mps > 0.0) {
      out += "- `lqr-epe` against `lqr`: position error x" + fmt("%.3f", lqr_epe->rms_pos_err_m / lqr->rms_pos_err_m) +
             ", velocity error x" + fmt("%.3f", lqr_epe->rms_vel_err_mps / lqr->rms_vel_err_mps);
      if (epe && epe->torque_tv_nmps > 0.0)
        out += ", torque variation x" + fmt("%.3f", lqr_epe->torque_tv_nmps / epe->torque_tv_nmps) + " of `smc-epe`'s";
      out += beats_all(runs, sc, ControllerKind::kLqrEpe, {ControllerKind::kLqr, ControllerKind::kSmc, ControllerKind::kSmcEpe})
                 ? "; it beats all three on both errors with no more torque variation than `smc-epe`.\n"
                 : "; it does **not** beat all three on both errors at no more torque variation than `smc-epe`.\n";
    }
    if (lqr && smc && smc->rms_pos_err_m > lqr->rms_pos_err_m)
      out += "- Why `smc` trails `lqr` in position: with theta_b_ref = 0 and no slope in its model it can "
             "hold a slope only through its surface; at s = 0 on a steady slope c1 theta* + c3 e_w = 0, an "
             "offset of (c1 / c3) r theta* = 3.2 m per rad of equilibrium lean, where LQR's offset is "
             "(n22 sin(alpha) - k1 theta*) / k3 (k1 theta* supplies most of the slope torque).\n";
    if (lqr && epe && epe->rms_vel_err_mps > lqr->rms_vel_err_mps)
      out += "- Why `smc-epe` is not below `lqr` in velocity: its surface (c = [15, 6, 0.5]) has zero dynamics "
             "with a 0.56 1/s pole, so the path lost at each corner or crest is made up slowly and with "
             "overshoot; LQR never makes it up (it keeps it as its slope offset), which costs position, not "
             "velocity.\n";
    for (const RunMetrics* m : here)
      if (m->model_guard_fraction > 0.0)
        out += "- `" + m->controller + "`: its model inversion (eq 18) was guarded on " +
               fmt("%.2f", 100.0 * m->model_guard_fraction) +
               " % of the ticks: with c2 = 6, c g-hat crosses zero at |theta_b + alpha| = 45.3 deg, so past "
               "39.2 deg (20 % of its upright value) the law raises c2 to hold it there.\n";
    out += "- RMS slope-estimate error (the EKF runs under every controller): " +
           ranking(here, &RunMetrics::rms_slope_err_rad, kDegPerRad, "deg") + ".\n\n";
  }
  return out;
}

}  // namespace twip::sim
