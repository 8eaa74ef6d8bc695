#pragma once
// RunFailureMonitor: the simulator's judge of a run that did not fall but is no upright run
// either (issue 12), from the plant's true state each tick; the firmware never sees it.
//
//   ran away     the path speed |v| exceeds max_speed_mps, or |v - v_ref| exceeds
//                max_vel_err_mps, or |p - p_ref| exceeds max_pos_err_m (a lost reference),
//                one of them without a break for hold_s (a biased gyro driving the robot off at 10 m/s; a wheel that
//                has lost the reference for good). Latches.
//   stopped      the firmware reported its runaway monitor's controlled stop (a tracking
//                trip on a sound vertical: the robot could not follow and holds at rest;
//                Telemetry::tracking_hold). Its reference no longer follows the scenario's, so
//                the run failed, though upright. Latches.
//   left ground  the wheel-centre x leaves the ground the loader validated: harmonic
//                ground on [kHarmonicCheckMin_m, kHarmonicCheckMax_m] (terrain.hpp),
//                piecewise ground between its first and last corner (the end segments
//                extend to infinity in the plant, but no scenario said they are there);
//                flat ground everywhere. Also when a 3D plant reports a wheel beyond the
//                side of the ground it models (Pose3d::off_ground_side: MuJoCo's height-field
//                strips are 0.45 track either side of each wheel's line). The run ends there
//                (scenario_run.hpp).
//
// The defaults are twice the firmware's speed limit (1 m/s) and errors no tracking run of
// the study comes near (its largest |p - p_ref| is 0.70 m, |v - v_ref| 0.79 m/s, both
// for a fraction of a second after a corner).

#include <string_view>

#include "sim_host/plant/plant_config.hpp"

namespace twip::sim {

struct RunFailure {
  // Which limit held for hold_s when the run was declared away (the first in this order).
  enum class Cause { kNone, kSpeed, kVelocityError, kPositionError };
  bool ran_away = false;
  bool left_ground = false;
  bool stopped = false;
  double ran_away_t_s = 0.0;  // time the condition had held for hold_s
  double stopped_t_s = 0.0;   // first tick the firmware reported its tracking hold
  Cause cause = Cause::kNone;
};

class RunFailureMonitor {
 public:
  struct Params {
    double max_speed_mps = 2.0;    // m/s, |v|, the path speed (r dtheta_w; MuJoCo: the axle's travel speed)
    double max_pos_err_m = 2.0;    // m, |p - p_ref|
    double max_vel_err_mps = 1.0;  // m/s, |v - v_ref|
    double hold_s = 1.0;           // s the excess must last to count
    double tick_s = 0.001;         // s per update

    const char* validate() const;
  };

  RunFailureMonitor(const Params& params, const TerrainSpec& terrain);

  // One tick's truth: wheel-centre x, path position/speed and their references; and whether
  // the firmware reported its tracking hold this tick.
  const RunFailure& update(double t_s, double x_m, double pos_m, double pos_ref_m, double vel_mps,
                           double vel_ref_mps, bool tracking_hold);
  // A 3D plant's wheel is beyond the side of its ground this tick: left ground. Latches.
  const RunFailure& off_ground_side() {
    failure_.left_ground = true;
    return failure_;
  }
  const RunFailure& failure() const { return failure_; }

 private:
  Params p_;
  double x_min_m_, x_max_m_;
  long speed_ticks_ = 0, vel_ticks_ = 0, pos_ticks_ = 0;  // consecutive ticks beyond each limit
  long hold_ticks_;
  RunFailure failure_{};
};

// The run log's `failure` column: "none", "stopped", "ran-away", "left-ground" (the later
// ones win when several hold).
std::string_view failure_name(const RunFailure& f);
// "", "speed", "velocity-error", "position-error".
const char* cause_name(RunFailure::Cause cause);

}  // namespace twip::sim
