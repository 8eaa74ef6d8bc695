#pragma once
// The comparison metrics of one run (issue 4), accumulated tick by tick from the run log's
// rows, so a run never has to be kept in memory or read back.
//
// Start window: the first start_window_s seconds after release are excluded from every
// metric except `fell`, `duration_s` and `max_abs_tilt_rad`. They are the catch from the
// release tilt (0.2 rad on paper-sine) and the reference's start ramp; what is compared is
// tracking over the terrain. max_abs_tilt_rad covers the whole run: it is how close the
// robot came to falling.
//   pos error  p - p_ref   (p = r theta_w, the plant's true path position)
//   vel error  r dtheta_w - v_ref
//   torque     the planar torque applied (sum of both motors, after saturation)
//   torque_tv  sum |tau_k - tau_k-1| / window duration: the chattering measure, N m/s
//   saturated  |tau| within 1e-6 of the planar budget (both motors at their limit)
//   slope err  alpha_hat - alpha (the EKF runs under every controller)
// Slope-estimate health (issue 12), over the whole run after release:
//   slope_hold_max_s    the longest stretch of ticks in which alpha_hat did not change while
//                       the loop balanced and the torque was below the budget (the EKF
//                       updates every 20 ms, so a live estimate reads 0.02)
//   slope_settle_max_s  piecewise ground only (NaN, "null" in JSON, otherwise): for each
//                       corner the wheel passes, the time from the first tick on the new
//                       segment (alpha equal to its slope) until |alpha_hat - alpha| <= 2 deg;
//                       an estimate still off at the next corner or the end counts the time
//                       until then. The max over the corners.
// ran_away / left_ground / stopped: the RunFailureMonitor's verdict (run_log.hpp `failure`
// column); stopped: the firmware's runaway monitor stopped tracking and held the robot at rest.

#include <limits>
#include <string>
#include <vector>

#include "sim_host/plant/plant_config.hpp"
#include "sim_host/report/run_log.hpp"

namespace twip::sim {

struct RunMetrics {
  std::string scenario;
  std::string controller;
  bool fell = false;
  double duration_s = 0.0;         // simulated time after release (to the fall, if any)
  double rms_pos_err_m = 0.0;
  double max_pos_err_m = 0.0;      // max |p - p_ref|
  double rms_vel_err_mps = 0.0;
  double max_vel_err_mps = 0.0;    // max |v - v_ref|
  double max_abs_tilt_rad = 0.0;
  double rms_torque_nm = 0.0;
  double torque_tv_nmps = 0.0;
  double sat_fraction = 0.0;       // of the ticks in the window
  double rms_slope_err_rad = 0.0;
  bool ran_away = false;
  bool left_ground = false;
  bool stopped = false;
  // Not an upright run: it fell, ran away, left the checked ground or was stopped by the firmware.
  bool failed() const { return fell || ran_away || left_ground || stopped; }
  // Not in summary.json: which runaway limit fired ("speed", "velocity-error",
  // "position-error"; "" when it did not run away), set by measured_run.
  const char* ran_away_cause = "";
  double slope_hold_max_s = 0.0;
  double slope_settle_max_s = std::numeric_limits<double>::quiet_NaN();
  // Simulated time inside the measurement window (after the start window). 0: the run ended
  // inside the start window, no tracking metric was measured (summary.json writes them as
  // null and twip-sim warns), which is not the same as zero error.
  double window_s = 0.0;
  // Not in summary.json (DESIGN.md fixes its keys): for smc and smc-epe, the fraction of
  // ticks in the window at which the SMC's model inversion is guarded (eq 18, |c g-hat| below
  // its floor), evaluated at the logged pitch and the slope the law assumes; -1 otherwise.
  double model_guard_fraction = -1.0;
};

class MetricsAccumulator {
 public:
  struct Params {
    double start_window_s = 2.0;  // s after release excluded from the tracking metrics
    double tick_s = 0.001;        // s, one row per tick
    double planar_budget_nm = 38.0;  // N m, sum of the two motors' torque limits
    // Slopes (rad) of the piecewise ground's segments in x order; empty for other grounds.
    std::vector<double> segment_slopes_rad{};
    double settle_tolerance_rad = 0.0349066;  // rad, 2 deg: "within" for slope_settle_max_s

    const char* validate() const;
  };

  explicit MetricsAccumulator(const Params& params) : p_(params) {}
  void add(const RunLogRow& row);
  RunMetrics finish(const std::string& scenario, const std::string& controller, bool fell) const;

  // The segment slopes of a terrain for Params::segment_slopes_rad (empty unless piecewise).
  static std::vector<double> segment_slopes(const TerrainSpec& terrain);

 private:
  Params p_;
  long rows_ = 0;
  long window_rows_ = 0;
  long saturated_rows_ = 0;
  double sum_pos2_ = 0.0, max_pos_ = 0.0;
  double sum_vel2_ = 0.0, max_vel_ = 0.0;
  double sum_tau2_ = 0.0, tv_ = 0.0;
  double sum_slope2_ = 0.0;
  double max_tilt_ = 0.0;
  double last_tau_ = 0.0;
  void track_slope(const RunLogRow& row);
  // slope health
  bool have_last_alpha_hat_ = false;
  double last_alpha_hat_ = 0.0;
  long held_rows_ = 0, max_held_rows_ = 0;
  int segment_ = -1;          // index into segment_slopes_rad the wheel is on, -1 unknown
  bool settling_ = false;     // a corner passed, estimate not yet within tolerance
  double settle_start_s_ = 0.0;
  double settle_max_s_ = 0.0;
  bool any_corner_ = false;
  double last_t_s_ = 0.0;
  bool ran_away_ = false, left_ground_ = false, stopped_ = false;
};

}  // namespace twip::sim
