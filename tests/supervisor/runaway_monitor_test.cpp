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

// The estimate 0.1 rad off the accelerometer's, settled through the 0.5 s low pass: a false
// vertical (a gyro offset the estimator cannot learn reads 0.18 rad), no controlled stop.
RunawayMonitor::Input off_vertical(RunawayMonitor& m, float v) {
  RunawayMonitor::Input in = tracking(v);
  in.theta_b_rad = 0.1f;
  run(m, in, 5000);
  REQUIRE(std::fabs(m.update(in).attitude_disagreement_rad - 0.1f) < 1e-3f);
  return in;
}

TEST_CASE("a condition that lapses restarts its timer: a 1.9 s speed error twice does not trip") {
  RunawayMonitor m{RunawayMonitor::Params{}};
  m.reset();
  RunawayMonitor::Input bad = off_vertical(m, 0.3f);
  const RunawayMonitor::Input good = bad;
  bad.vel_mps = -0.6f;  // 0.9 m/s behind the reference
  CHECK_FALSE(run(m, bad, 1900).tripped());
  CHECK_FALSE(run(m, good, 1).tripped());
  CHECK_FALSE(run(m, bad, 1900).tripped());
  const RunawayCheck c = run(m, bad, 100);
  CHECK(c.cause == RunawayCause::kSpeedError);
  CHECK_FALSE(c.holding());
}

TEST_CASE("GIVEN a position error of 2 m on a false vertical WHEN it lasts 1 s THEN the monitor trips on position") {
  RunawayMonitor m{RunawayMonitor::Params{}};
  m.reset();
  RunawayMonitor::Input in = off_vertical(m, 0.3f);
  in.pos_err_m = -2.0f;
  CHECK_FALSE(run(m, in, 999).tripped());
  const RunawayCheck c = run(m, in, 1);
  CHECK(c.cause == RunawayCause::kPositionError);
  CHECK_FALSE(c.holding());
}

TEST_CASE("GIVEN a stalled robot on a sound vertical (1 mrad of disagreement) WHEN its position error passes 1.5 m "
          "for 1 s THEN the monitor holds instead of tripping, once; a second trip latches the FAULT cause") {
  RunawayMonitor m{RunawayMonitor::Params{}};
  m.reset();
  RunawayMonitor::Input in = tracking(0.0f);
  in.vel_ref_mps = 0.3f;  // standing on a slope it cannot climb
  in.theta_b_rad = 0.301f;
  in.accel_theta_rad = 0.300f;
  in.pos_err_m = -1.6f;
  CHECK_FALSE(run(m, in, 999).holding());
  // WHEN the position error has held 1 s
  RunawayCheck c = m.update(in);
  // THEN it holds: no FAULT cause, the hold began this tick and names its trip
  CHECK_FALSE(c.tripped());
  CHECK(c.hold_began);
  CHECK(c.holding());
  CHECK(c.hold_cause == RunawayCause::kPositionError);
  // AND the hold stays, beginning only once; the reference at rest where the robot stands ends both errors
  in.vel_ref_mps = 0.0f;
  in.pos_err_m = 0.0f;
  c = run(m, in, 10000);
  CHECK(c.holding());
  CHECK_FALSE(c.hold_began);
  CHECK_FALSE(c.tripped());
  // AND a robot that cannot even hold still (rolling back 1.6 m from the hold) trips for good
  in.pos_err_m = -1.6f;
  CHECK_FALSE(run(m, in, 999).tripped());
  c = m.update(in);
  CHECK(c.cause == RunawayCause::kPositionError);
  CHECK_FALSE(c.hold_began);
  // AND reset() (the next release) clears the hold
  m.reset();
  CHECK_FALSE(m.update(tracking(0.0f)).holding());
}

TEST_CASE("a speed-error trip on a sound vertical holds too; the speed and attitude trips never hold") {
  RunawayMonitor m{RunawayMonitor::Params{}};
  m.reset();
  RunawayMonitor::Input pushed = tracking(0.3f);
  pushed.vel_mps = -0.6f;  // pushed back against the reference for 2 s
  const RunawayCheck c = run(m, pushed, 2000);
  CHECK(c.hold_cause == RunawayCause::kSpeedError);
  CHECK_FALSE(c.tripped());
  // GIVEN speed beyond the limit on a sound vertical: FAULT at once
  RunawayMonitor fast{RunawayMonitor::Params{}};
  fast.reset();
  const RunawayCheck f = run(fast, tracking(1.6f), 500);
  CHECK(f.cause == RunawayCause::kSpeed);
  CHECK_FALSE(f.holding());
  // GIVEN hold_max_disagreement_rad = 0: no hold at all
  RunawayMonitor::Params never;
  never.hold_max_disagreement_rad = 0.0f;
  RunawayMonitor strict{never};
  strict.reset();
  const RunawayCheck s = run(strict, pushed, 2000);
  CHECK(s.cause == RunawayCause::kSpeedError);
  CHECK_FALSE(s.holding());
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
  p = RunawayMonitor::Params{};
  p.hold_max_disagreement_rad = 0.25f;  // above the attitude trip's 0.2 rad: a false vertical could hold
  CHECK(std::string(p.validate()) == "hold_max_disagreement_rad");
  p.hold_max_disagreement_rad = -0.01f;
  CHECK(std::string(p.validate()) == "hold_max_disagreement_rad");
}
