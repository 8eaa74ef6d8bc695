#include "firmware/estimation/slope_ekf.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>

#include "tests/estimation/eq12_plant.hpp"

using twip::SlopeEkf;
using twip::SlopeObservationModel;
using twip::SlopeUpdateStatus;
using twip::test::Eq12Plant;
using twip::test::Noise;

namespace {

constexpr double kDeg = 3.14159265358979 / 180.0;
constexpr double kDt = 0.001;

// Drives the paper's robot (eq 1-2) along p_ref = 0.3 sin(1.5 t) m on a fixed slope under LQR
// and feeds the EKF noisy estimates: pitch 1 mrad, pitch rate 6 mrad/s (the BMI088 model's
// per-sample noise), wheel rate 30 mrad/s (encoder-and-driver odometry), applied torque exact.
struct Scenario {
  Eq12Plant plant;
  SlopeEkf ekf;
  Noise noise{7};
  double t = 0.0;
  double tau = 0.0;
  double amplitude_m = 0.3;  // of the back-and-forth reference
  twip::SlopeEstimate last{};

  Scenario(double alpha, const SlopeEkf::Params& params) : plant(alpha, kDt), ekf(twip::RobotParams{}, params) {}

  SlopeEkf::Input sense() {
    const auto& s = plant.state();
    SlopeEkf::Input in;
    in.theta_b_rad = static_cast<float>(s.theta_b + noise(0.001));
    in.dtheta_b_radps = static_cast<float>(s.dtheta_b + noise(0.006));
    in.dtheta_w_radps = static_cast<float>(s.dtheta_w + noise(0.03));
    in.tau_applied_nm = static_cast<float>(tau);
    in.balancing = true;
    return in;
  }

  // One control tick: sense, estimate, command, integrate.
  twip::SlopeEstimate tick(SlopeEkf::Input in) {
    last = ekf.update(in);
    tau = plant.control(amplitude_m * std::sin(1.5 * t), 1.5 * amplitude_m * std::cos(1.5 * t));
    plant.step(tau);
    t += kDt;
    return last;
  }
  twip::SlopeEstimate tick() { return tick(sense()); }

  // Seconds until |alpha_hat - alpha| stays below tol up to `until`; -1 if it never settles.
  double settle_time(double alpha, double tol, double until) {
    double settled_at = -1.0;
    while (t < until) {
      const double now = t;
      const auto e = tick();
      const bool inside = std::fabs(e.alpha_rad - alpha) < tol;
      if (inside && settled_at < 0.0) settled_at = now;
      if (!inside) settled_at = -1.0;
    }
    return settled_at;
  }
};

SlopeEkf::Params defaults() { return SlopeEkf::Params{}; }

}  // namespace

TEST_CASE("the analytic Jacobians of every observation model match central differences") {
  const auto k = twip::InertiaTermsT<double>::from(twip::RobotParamsT<double>{});
  // GIVEN windows of brisk motion (rates of several rad/s, pitch away from upright)
  const twip::SlopeWindowT<double> windows[] = {
      {0.02, 0.10, 0.8, 3.0, 0.12, 1.1, 2.0, -1.2, 0.11, 2.1, -0.9},
      {0.05, -0.3, -2.0, -6.0, -0.2, 1.5, 4.0, 5.0, -0.25, -7.0, 3.0},
      {0.02, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}};
  const SlopeObservationModel models[] = {SlopeObservationModel::kWheelTorque,
                                          SlopeObservationModel::kPaperBody,
                                          SlopeObservationModel::kTorqueFree};
  for (const auto& w : windows) {
    for (const auto model : models) {
      for (const double alpha : {-0.5, -0.1, 0.0, 0.2, 0.6}) {
        // WHEN H is compared with (h(a + e) - h(a - e)) / 2e, e = 1e-6
        const double e = 1e-6;
        const double fd = (twip::observe(model, k, 0.1, w, alpha + e).h -
                           twip::observe(model, k, 0.1, w, alpha - e).h) /
                          (2 * e);
        // THEN they agree to 1e-6 N m/rad (the difference's truncation error is ~ e^2 h''' ~ 1e-11)
        CHECK(twip::observe(model, k, 0.1, w, alpha).dh_dalpha ==
              doctest::Approx(fd).epsilon(1e-7).scale(10));
      }
    }
  }
}

TEST_CASE("the wheel-equation EKF finds a 10 deg slope within 0.5 deg in under 2 s") {
  // GIVEN the robot balancing and driving back and forth on a 10 deg slope, EKF starting at 0
  for (const double slope_deg : {10.0, -10.0}) {
    Scenario sc(slope_deg * kDeg, defaults());
    // WHEN 5 s pass
    const double settled = sc.settle_time(slope_deg * kDeg, 0.5 * kDeg, 2.0);
    double sum_sq = 0.0;
    int n = 0;
    while (sc.t < 5.0) {
      const double e = sc.tick().alpha_rad - slope_deg * kDeg;
      CHECK(std::fabs(e) < 0.5 * kDeg);
      sum_sq += e * e;
      ++n;
    }
    const double rms_deg = std::sqrt(sum_sq / n) / kDeg;
    std::printf("slope %+.0f deg: within 0.5 deg from t = %.3f s, rms error 2..5 s %.3f deg\n",
                slope_deg, settled, rms_deg);
    // THEN the estimate is within 0.5 deg from before 2 s on and stays there to 5 s
    CHECK(settled >= 0.0);
    CHECK(settled < 2.0);
    CHECK(rms_deg < 0.25);
  }
}

TEST_CASE(
    "the paper's body-equation model (eq 24) is weaker: slow when driving, blind when still") {
  const auto k = twip::InertiaTermsT<double>::from(twip::RobotParamsT<double>{});
  for (const double amplitude : {0.3, 0.0}) {
    // GIVEN the 10 deg run, driving back and forth (0.68 m/s^2 swings) or standing still,
    // once with eq (2) and once with the paper's eq (24)
    double error_deg[2] = {0, 0};
    double mean_abs_h[2] = {0, 0};
    const SlopeObservationModel models[2] = {SlopeObservationModel::kWheelTorque,
                                             SlopeObservationModel::kPaperBody};
    for (int m = 0; m < 2; ++m) {
      SlopeEkf::Params p = defaults();
      p.model = models[m];
      // eq (24)'s residual carries m11 = 5.3 kg m^2 times the pitch-rate noise at the window
      // ends, 5.3 sqrt(2) 6 mrad/s / 20 ms = 2.2 N m: its R is set to match, not to handicap it
      if (m == 1) p.torque_noise_nm2 = 5.0f;
      Scenario sc(10.0 * kDeg, p);
      sc.amplitude_m = amplitude;
      // WHEN 2 s pass; |dh/dalpha| of the continuous forms (slope_observation.hpp) is averaged
      int n = 0;
      while (sc.t < 2.0) {
        const auto& s = sc.plant.state();
        double ddb = 0, ddw = 0;
        sc.plant.accel(s, sc.tau, &ddb, &ddw);
        const double c = std::cos(s.theta_b + 10 * kDeg), sn = std::sin(s.theta_b + 10 * kDeg);
        mean_abs_h[m] += std::fabs(m == 0 ? k.n22 * std::cos(10 * kDeg) - k.m12 * sn * ddb -
                                                k.m12 * c * s.dtheta_b * s.dtheta_b
                                          : k.m12 * sn * ddw);
        ++n;
        sc.tick();
      }
      mean_abs_h[m] /= n;
      error_deg[m] = std::fabs(sc.last.alpha_rad / kDeg - 10.0);
    }
    std::printf(
        "%s, after 2 s: eq (2) error %.3f deg, mean |H| %.2f N m/rad; "
        "eq (24) error %.3f deg, mean |H| %.3f N m/rad\n",
        amplitude > 0 ? "driving" : "standing", error_deg[0], mean_abs_h[0], error_deg[1],
        mean_abs_h[1]);
    // THEN eq (2) is within 0.5 deg either way. eq (24)'s sensitivity, m12 sin(th_b + a) ddth_w,
    // is 0.21 N m/rad per rad/s^2 of wheel acceleration: driving, it is more than 5 times below
    // eq (2)'s n22 cos a and ends further off; standing still H is ~0, P never shrinks, and the
    // noise that leaks through the near-zero H walks the estimate away (to the clamp here)
    CHECK(error_deg[0] < 0.5);
    CHECK(mean_abs_h[1] * 5.0 < mean_abs_h[0]);
    CHECK(error_deg[1] > error_deg[0]);
    if (amplitude == 0.0) CHECK(error_deg[1] > 8.0);
  }
}

TEST_CASE("on a ground of constant curvature the slope is tracked without lag") {
  // GIVEN the robot driving forward at 0.3 m/s over a ground whose slope grows 0.25 rad/m
  // (14 deg/m, 4.3 deg/s: the steepest stretch of paper-sine curves 0.72 rad/m), from -10 deg
  const double kappa = 0.25;
  const double alpha0 = -10.0 * kDeg;
  Scenario sc(alpha0, defaults());
  double sum_sq = 0.0;
  int n = 0;
  // WHEN 6 s pass (1.8 m, the slope rises to +16 deg); the error is taken from 2 s on
  while (sc.t < 6.0) {
    const double alpha = alpha0 + kappa * sc.plant.state().theta_w * 0.107;
    sc.plant.set_slope(alpha);
    const twip::SlopeEstimate e = sc.ekf.update(sc.sense());
    sc.last = e;
    sc.tau = sc.plant.control(0.3 * sc.t, 0.3);
    sc.plant.step(sc.tau);
    sc.t += kDt;
    if (sc.t >= 2.0) {
      sum_sq += (e.alpha_rad - alpha) * (e.alpha_rad - alpha);
      ++n;
    }
  }
  const double rms_deg = std::sqrt(sum_sq / n) / kDeg;
  std::printf("curvature 0.25 rad/m at 0.3 m/s: rms error 2..6 s %.3f deg, kappa estimate %.3f\n",
              rms_deg, sc.last.curvature_radpm);
  // THEN the error stays at the noise level (a random walk lagging 0.18 s would be 0.8 deg
  // behind) and the curvature state has found the ground's curvature
  CHECK(rms_deg < 0.3);
  CHECK(sc.last.curvature_radpm == doctest::Approx(kappa).epsilon(0.3));
}

TEST_CASE("a rate glitch at a window boundary is gated out") {
  // GIVEN a converged filter on a 10 deg slope
  Scenario sc(10.0 * kDeg, defaults());
  while (sc.t < 3.0 || sc.last.status != SlopeUpdateStatus::kUpdated) sc.tick();
  const float before = sc.last.alpha_rad;
  const uint32_t rejected_before = sc.ekf.rejected_count();
  // WHEN the window's end sample carries a 5 rad/s wheel-rate glitch (an encoder hiccup)
  int closed = 0;
  int rejected = 0;
  const int w = static_cast<int>(sc.ekf.window_ticks());
  for (int i = 0; i < 2 * w; ++i) {
    SlopeEkf::Input in = sc.sense();
    if (i == w - 1) in.dtheta_w_radps += 5.0f;
    const auto e = sc.tick(in);
    if (e.status != SlopeUpdateStatus::kPending) ++closed;
    if (e.status == SlopeUpdateStatus::kRejected) ++rejected;
  }
  // THEN the two windows sharing that sample are rejected and the slope does not move
  CHECK(closed == 2);
  CHECK(rejected == 2);
  CHECK(sc.ekf.rejected_count() == rejected_before + 2);
  CHECK(std::fabs(sc.last.alpha_rad - before) < 1e-6f);
}

TEST_CASE("after a real slope change the filter re-acquires") {
  // GIVEN a filter converged on 5 deg
  Scenario sc(5.0 * kDeg, defaults());
  while (sc.t < 3.0) sc.tick();
  // WHEN the ground steps to 15 deg (a corner)
  sc.plant.set_slope(15.0 * kDeg);
  const double t0 = sc.t;
  const double settled = sc.settle_time(15.0 * kDeg, 0.5 * kDeg, t0 + 4.0);
  std::printf("5 -> 15 deg step: within 0.5 deg %.3f s after the corner\n", settled - t0);
  // THEN within 1 s the estimate is within 0.5 deg of the new slope
  CHECK(settled >= 0.0);
  CHECK(settled - t0 < 1.0);
}

TEST_CASE("the estimate is frozen while saturated or not balancing") {
  for (const bool saturate : {true, false}) {
    // GIVEN a converged filter
    Scenario sc(10.0 * kDeg, defaults());
    while (sc.t < 3.0) sc.tick();
    const float before = sc.last.alpha_rad;
    // WHEN for 1 s the torque is nonsense while the motors saturate / the robot is not balancing
    for (int i = 0; i < 1000; ++i) {
      SlopeEkf::Input in = sc.sense();
      in.tau_applied_nm = 30.0f;
      in.saturated = saturate;
      in.balancing = saturate;  // saturated while balancing, or not balancing at all
      const auto e = sc.tick(in);
      // THEN the estimate does not move and P grows but stays bounded
      REQUIRE(e.status == SlopeUpdateStatus::kFrozen);
      REQUIRE(e.alpha_rad == before);
      REQUIRE(e.variance_rad2 > 0.0f);
      REQUIRE(e.variance_rad2 <= SlopeEkf::Params{}.p_max_rad2);
    }
  }
}

TEST_CASE("the estimate is clamped to alpha_max and P stays positive and bounded") {
  // GIVEN a robot on a 45 deg slope, beyond the 35 deg bound
  Scenario sc(45.0 * kDeg, defaults());
  float p_min = 1e9f, p_max = 0.0f;
  // WHEN the filter runs for 3 s
  while (sc.t < 3.0) {
    const auto e = sc.tick();
    p_min = std::fmin(p_min, e.variance_rad2);
    p_max = std::fmax(p_max, e.variance_rad2);
    // THEN alpha never exceeds 35 deg
    REQUIRE(std::fabs(e.alpha_rad) <= SlopeEkf::Params{}.alpha_max_rad);
  }
  CHECK(sc.last.alpha_rad == doctest::Approx(SlopeEkf::Params{}.alpha_max_rad));
  CHECK(p_min > 0.0f);
  CHECK(p_max <= SlopeEkf::Params{}.p_max_rad2);
}

TEST_CASE("non-finite input leaves the estimate untouched and is reported") {
  Scenario sc(10.0 * kDeg, defaults());
  while (sc.t < 2.0) sc.tick();
  const float before = sc.last.alpha_rad;
  SlopeEkf::Input in = sc.sense();
  in.dtheta_w_radps = NAN;
  const auto e = sc.tick(in);
  CHECK(e.status == SlopeUpdateStatus::kBadInput);
  CHECK(e.alpha_rad == before);
  CHECK(std::isfinite(e.variance_rad2));
  // and the filter carries on afterwards
  const double settled = sc.settle_time(10.0 * kDeg, 0.5 * kDeg, sc.t + 1.0);
  CHECK(settled >= 0.0);
}

TEST_CASE("validate names the bad field") {
  const twip::RobotParams robot;
  SlopeEkf::Params p;
  CHECK(p.validate(robot) == nullptr);
  p.window_s = 0.0004f;  // under half a tick at 1 kHz
  CHECK(std::string(p.validate(robot)) == "window_s");
  p.window_s = 0.0205f;  // 20.5 ticks: the window would not be the 20.5 ms asked for
  CHECK(std::string(p.validate(robot)) == "window_s");
  p = {};
  p.torque_noise_nm2 = NAN;
  CHECK(std::string(p.validate(robot)) == "torque_noise_nm2");
  p = {};
  twip::RobotParams bodyless = robot;
  bodyless.m_b = -1.0f;
  CHECK(std::string(p.validate(bodyless)) == "robot");
}

TEST_CASE("the window is held in seconds: 20 ticks at 1 kHz, 10 at 500 Hz, each window 20 ms long") {
  const twip::RobotParams robot;
  for (const float dt : {0.001f, 0.002f}) {
    CAPTURE(dt);
    // GIVEN the default window_s on a loop of tick dt
    SlopeEkf::Params p;
    p.dt_s = dt;
    REQUIRE(p.validate(robot) == nullptr);
    SlopeEkf ekf(robot, p);
    CHECK(ekf.window_ticks() == static_cast<uint32_t>(std::lround(0.02f / dt)));
    // WHEN a balancing robot stands still (the first update opens the window)
    SlopeEkf::Input in;
    in.balancing = true;
    REQUIRE(ekf.update(in).status == SlopeUpdateStatus::kPending);
    int ticks = 1;
    while (ekf.update(in).status == SlopeUpdateStatus::kPending && ticks < 100) ++ticks;
    // THEN the first window closes after 20 ms of ticks
    CHECK(static_cast<float>(ticks) * dt == doctest::Approx(0.02f));
  }
}
