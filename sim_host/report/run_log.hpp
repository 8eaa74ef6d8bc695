#pragma once
// The run-log CSV of DESIGN.md section 5: a header row, then one row per control tick.
// State columns are the plant's true state at the start of the tick; tau_applied_nm is the
// planar torque held over the tick that follows. Numbers are printed with std::to_chars at
// 9 significant digits (locale-independent, the same bytes on every run).

#include <cstdio>
#include <string>
#include <string_view>

#include "hal/types/control_output.hpp"

namespace twip::sim {

struct RunLogRow {
  double t_s = 0.0;
  double x_m = 0.0;              // wheel-centre x
  double z_m = 0.0;              // wheel-centre z
  double alpha_rad = 0.0;        // slope under the wheel
  double theta_b_rad = 0.0;
  double dtheta_b_radps = 0.0;
  double theta_w_rad = 0.0;
  double dtheta_w_radps = 0.0;
  double tau_cmd_nm = 0.0;       // planar torque the controller asked for
  double tau_applied_nm = 0.0;   // planar torque the motors applied over the next tick
  double pos_m = 0.0;            // path position r theta_w
  double pos_ref_m = 0.0;
  double vel_mps = 0.0;          // path speed r dtheta_w
  double vel_ref_mps = 0.0;
  double theta_b_ref_rad = 0.0;
  double alpha_hat_rad = 0.0;
  std::string_view mode;         // mode_name() of the loop's mode, or "open-loop"
  // Yaw and the plane (after `mode`): the plant's true heading and yaw rate at the start of
  // the tick, the firmware's yaw-rate reference, the axle's horizontal track, and each
  // motor's torque applied over the tick that follows (their sum is tau_applied_nm).
  double psi_rad = 0.0;
  double dpsi_radps = 0.0;
  double dpsi_ref_radps = 0.0;
  double plane_x_m = 0.0;
  double plane_y_m = 0.0;
  double tau_left_nm = 0.0;
  double tau_right_nm = 0.0;
  // The simulator's verdict so far (sim_host/sil/run_failure_monitor.hpp): "none",
  // "stopped" (the firmware's controlled stop, latched), "ran-away" (latched) or "left-ground"
  // (the last row of a run that left the checked ground)
  std::string_view failure = "none";
};

inline constexpr const char* kRunLogHeader =
    "t_s,x_m,z_m,alpha_rad,theta_b_rad,dtheta_b_radps,theta_w_rad,dtheta_w_radps,tau_cmd_nm,"
    "tau_applied_nm,pos_m,pos_ref_m,vel_mps,vel_ref_mps,theta_b_ref_rad,alpha_hat_rad,mode,"
    "psi_rad,dpsi_radps,dpsi_ref_radps,plane_x_m,plane_y_m,tau_left_nm,tau_right_nm,failure";
inline constexpr const char* kOpenLoopMode = "open-loop";

// "boot", "standby", "balance", "fault".
const char* mode_name(Mode mode);

// Appends one CSV line (with its '\n') to `out`.
void append_run_log_row(std::string& out, const RunLogRow& row);

class RunLog {
 public:
  // Creates (truncates) `path` and writes the header; throws std::runtime_error naming the
  // path when it cannot be opened.
  explicit RunLog(const std::string& path);
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  void append(const RunLogRow& row);
  // Writes what is buffered and closes the file; throws std::runtime_error on a write error.
  void close();

 private:
  void flush_buffer();

  std::string path_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
};

}  // namespace twip::sim
