#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "scenario_files.hpp"
#include "sim_host/report/run_log.hpp"

using namespace twip::sim;

TEST_CASE("a run-log row prints the DESIGN.md columns in order, at 9 significant digits") {
  // GIVEN a row with distinct values in every column
  RunLogRow r;
  r.t_s = 0.001;
  r.x_m = 1.0 / 3.0;
  r.z_m = -2.5;
  r.alpha_rad = 0.1;
  r.theta_b_rad = 0.2;
  r.dtheta_b_radps = -0.3;
  r.theta_w_rad = 4.0;
  r.dtheta_w_radps = 5e-12;
  r.tau_cmd_nm = 38.0;
  r.tau_applied_nm = 37.5;
  r.pos_m = 123456789.123;
  r.pos_ref_m = 0.0;
  r.vel_mps = 0.3;
  r.vel_ref_mps = 0.3;
  r.theta_b_ref_rad = -0.05;
  r.alpha_hat_rad = 0.09;
  r.mode = "balance";
  r.psi_rad = 1.5;
  r.dpsi_radps = -0.25;
  r.dpsi_ref_radps = 0.5;
  r.plane_x_m = 2.0;
  r.plane_y_m = -3.0;
  r.tau_left_nm = 18.5;
  r.tau_right_nm = 19.0;
  std::string out;
  append_run_log_row(out, r);
  // THEN it is exactly this line
  CHECK(out ==
        "0.001,0.333333333,-2.5,0.1,0.2,-0.3,4,5e-12,38,37.5,123456789,0,0.3,0.3,-0.05,0.09,balance,"
        "1.5,-0.25,0.5,2,-3,18.5,19,none\n");
  // AND the header starts with DESIGN.md section 5's 17 columns, column for column, then the
  // yaw and plane columns and the failure verdict follow
  CHECK(std::string(kRunLogHeader) ==
        "t_s,x_m,z_m,alpha_rad,theta_b_rad,dtheta_b_radps,theta_w_rad,dtheta_w_radps,tau_cmd_nm,"
        "tau_applied_nm,pos_m,pos_ref_m,vel_mps,vel_ref_mps,theta_b_ref_rad,alpha_hat_rad,mode,"
        "psi_rad,dpsi_radps,dpsi_ref_radps,plane_x_m,plane_y_m,tau_left_nm,tau_right_nm,failure");
  CHECK(std::string(mode_name(twip::Mode::kFault)) == "fault");
}

TEST_CASE("a run log file holds the header and every appended row, across buffer flushes") {
  // GIVEN 50000 rows, more than one 1 MiB buffer's worth
  const std::string path = (twip::test::scratch_dir() / "log.csv").string();
  {
    RunLog log(path);
    RunLogRow r;
    r.mode = kOpenLoopMode;
    for (int i = 0; i < 50000; ++i) {
      r.t_s = i * 0.001;
      log.append(r);
    }
    log.close();
  }
  // THEN the file has the header, 50000 rows, and the last row is the last appended
  std::ifstream in(path);
  std::string line, last;
  std::getline(in, line);
  CHECK(line == kRunLogHeader);
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    last = line;
  }
  CHECK(rows == 50000);
  CHECK(last.rfind("49.999,", 0) == 0);
  // AND an unwritable path is an error naming it
  CHECK_THROWS_WITH(RunLog("/nonexistent/dir/log.csv"), doctest::Contains("/nonexistent/dir/log.csv"));
}
