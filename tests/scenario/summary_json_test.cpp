#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim_host/report/summary_json.hpp"

using namespace twip::sim;

namespace {

RunMetrics measured() {
  RunMetrics m{std::string("flat-ramp"), std::string("lqr")};
  m.duration_s = 3.0;
  m.window_s = 1.0;
  m.rms_pos_err_m = 0.25;
  return m;
}

}  // namespace

TEST_CASE("a non-finite metric is never written to summary.json: the summary names the run and the key") {
  RunMetrics m = measured();
  m.rms_vel_err_mps = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH_AS(summary_json({m}), "summary.json: flat-ramp/lqr: metric rms_vel_err_mps is not finite; a diverged run is not a result (not written)",
                       std::runtime_error);
  m.rms_vel_err_mps = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(summary_json({m}), std::runtime_error);
}

TEST_CASE("a run that ended inside the start window has window_s 0 and null tracking metrics, not zeros") {
  RunMetrics m = measured();
  m.window_s = 0.0;
  m.rms_pos_err_m = 0.0;
  m.max_abs_tilt_rad = 0.2;
  const std::string json = summary_json({m});
  CHECK(json.find("\"rms_pos_err_m\": null") != std::string::npos);
  CHECK(json.find("\"rms_slope_err_rad\": null") != std::string::npos);
  CHECK(json.find("\"max_abs_tilt_rad\": 0.2") != std::string::npos);  // measured over the whole run
  CHECK(json.find("\"duration_s\": 3") != std::string::npos);
  CHECK(json.find("\"window_s\": 0,") != std::string::npos);
  // a measured run has no null tracking metric (slope_settle_max_s is null off piecewise ground)
  const std::string full = summary_json({measured()});
  for (const char* key : {"rms_pos_err_m", "max_pos_err_m", "rms_vel_err_mps", "max_vel_err_mps", "rms_torque_nm",
                          "torque_tv_nmps", "sat_fraction", "rms_slope_err_rad", "window_s"})
    CHECK(full.find(std::string(key).append("\": null")) == std::string::npos);
}
