#pragma once
// The "honest reading" of a study for out/report.md, phrased from the measured numbers only:
// falls, the rank of every controller on RMS position and velocity error, whether the
// paper's ordering (SMC+EPE best, then SMC, then LQR) holds, how lqr-epe compares
// (ratios against LQR, its torque variation against smc-epe), and the slope estimate.

#include <string>
#include <vector>

#include "firmware/control/controller_kinds.hpp"
#include "sim_host/report/metrics.hpp"

namespace twip::sim {

// Markdown paragraphs, one section per scenario in the order the runs are listed.
std::string study_reading(const std::vector<RunMetrics>& runs);

// True when `controller` has strictly lower RMS position and velocity error than each of
// `others` on `scenario`, and (when smc-epe is among them) no higher torque variation than
// smc-epe. False when any of them is missing.
bool beats_all(const std::vector<RunMetrics>& runs, const std::string& scenario, ControllerKind controller,
               const std::vector<ControllerKind>& others);

}  // namespace twip::sim
