#include "firmware/supervisor/runaway_monitor.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>

using twip::RunawayCause;
using twip::RunawayCheck;
using twip::RunawayMonitor;

namespace {

RunawayCheck run(RunawayMonitor& m, const RunawayMonitor::Input& in, int ticks) {
  RunawayCheck c;
  for (int i = 0; i < ticks; ++i) c = m.update(in);
  return c;
}

RunawayMonitor::Input tracking(float v) {
  RunawayMonitor::Input in;
  in.vel_mps = v;
  in.vel_ref_mps = v;
  in.accel_valid = true;
  return in;
}

}  // namespace

TEST_CASE("GIVEN a robot tracking its reference WHEN a minute passes THEN nothing trips") {
  RunawayMonitor m{RunawayMonitor::Params{}};
  m.reset();
  RunawayMonitor::Input in = tracking(1.0f);
  in.pos_err_m = 0.15f;  // a corner's deficit
  in.theta_b_rad = 0.10f;
  in.accel_theta_rad = 0.02f;  // body acceleration read as tilt, inside the limit
  CHECK_FALSE(run(m, in, 60000).tripped());
}

TEST_CASE("GIVEN a speed beyond the limit WHEN it lasts speed_time_s THEN the monitor trips on speed, and not before") {
  RunawayMonitor m{RunawayMonitor::Params{}};
  m.reset();
  const RunawayMonitor::Input in = tracking(1.6f);  // the reference itself is wrong: no speed error
  CHECK_FALSE(run(m, in, 499).tripped());
  CHECK(run(m, in, 1).cause == RunawayCause::kSpeed);
  // AND the cause stays latched when the condition goes
  CHECK(run(m, tracking(0.3f), 100).cause == RunawayCause::kSpeed);
  // AND reset() clears it
  m.reset();
  CHECK_FALSE(m.update(tracking(0.3f)).tripped());
}

TEST_CASE("a condition that lapses restarts its timer: a 1.9 s speed error twice does not trip") {
  RunawayMonitor m{RunawayMonitor::Params{}};
  m.reset();
  RunawayMonitor::Input bad = tracking(0.3f);
  bad.vel_mps = -0.6f;  // 0.9 m/s behind the reference
  CHECK_FALSE(run(m, bad, 1900).tripped());
  CHECK_FALSE(run(m, tracking(0.3f), 1).tripped());
  CHECK_FALSE(run(m, bad, 1900).tripped());
  CHECK(run(m, bad, 100).cause == RunawayCause::kSpeedError);
}

TEST_CASE("GIVEN a position error of 2 m WHEN it lasts 1 s THEN the monitor trips on position") {
  RunawayMonitor m{RunawayMonitor::Params{}};
  m.reset();
  RunawayMonitor::Input in = tracking(0.3f);
  in.pos_err_m = -2.0f;
  CHECK(run(m, in, 1000).cause == RunawayCause::kPositionError);
}

TEST_CASE("GIVEN an estimated pitch 0.3 rad off the accelerometer's WHEN the low pass has caught up and 1 s "
          "passed THEN the monitor trips on attitude; stale accelerometer ticks do not feed the filter") {
  RunawayMonitor m{RunawayMonitor::Params{}};
  m.reset();
  RunawayMonitor::Input in = tracking(0.3f);
  in.theta_b_rad = 0.05f;
  in.accel_theta_rad = 0.35f;
  in.accel_valid = false;
  CHECK(run(m, in, 5000).attitude_disagreement_rad == 0.0f);
  in.accel_valid = true;
  // 0.5 s low pass: |lp| passes 0.2 rad after 0.55 s (1 - e^-1.1 = 0.67 of 0.3), then 1 s held
  CHECK_FALSE(run(m, in, 1400).tripped());
  const RunawayCheck c = run(m, in, 300);
  CHECK(c.cause == RunawayCause::kAttitude);
  CHECK(c.attitude_disagreement_rad == doctest::Approx(-0.3f).epsilon(0.05));
}

TEST_CASE("Params::validate names the bad field") {
  RunawayMonitor::Params p;
  CHECK(p.validate() == nullptr);
  p.max_speed_mps = 0.0f;
  CHECK(std::string(p.validate()) == "max_speed_mps");
  p = RunawayMonitor::Params{};
  p.attitude_time_s = NAN;
  CHECK(std::string(p.validate()) == "attitude_time_s");
}
