#include <doctest/doctest.h>

#include <cmath>

#include "sim_host/report/metrics.hpp"

using namespace twip::sim;

namespace {

RunLogRow row(double t, double alpha, double alpha_hat, double tau = 0.0) {
  RunLogRow r;
  r.t_s = t;
  r.alpha_rad = alpha;
  r.alpha_hat_rad = alpha_hat;
  r.tau_applied_nm = tau;
  r.mode = "balance";
  return r;
}

}  // namespace

TEST_CASE("slope_hold_max_s: the longest unchanged estimate while balancing and unsaturated") {
  MetricsAccumulator::Params p;
  p.start_window_s = 0.0;
  MetricsAccumulator acc(p);
  int k = 0;
  // GIVEN an estimate that moves every tick, then holds for 250 ticks, then holds 400 ticks
  // of which 200 are at the torque budget (saturated ticks break a hold)
  for (; k < 100; ++k) acc.add(row(k * 1e-3, 0.0, k * 1e-4));
  for (int i = 0; i < 250; ++i, ++k) acc.add(row(k * 1e-3, 0.0, 0.5));
  for (int i = 0; i < 400; ++i, ++k) acc.add(row(k * 1e-3, 0.0, 0.7, i >= 100 && i < 300 ? 38.0 : 0.0));
  const RunMetrics m = acc.finish("s", "c", false);
  // THEN the hold is the 250 ticks that showed 0.5 (the saturated ticks split the 0.7 hold)
  CHECK(m.slope_hold_max_s == doctest::Approx(0.250));
  CHECK(std::isnan(m.slope_settle_max_s));  // no piecewise ground given
}

TEST_CASE("slope_settle_max_s: time from reaching each new segment until the estimate is within 2 deg") {
  MetricsAccumulator::Params p;
  p.start_window_s = 0.0;
  p.segment_slopes_rad = {0.0, 0.2, -0.1};
  MetricsAccumulator acc(p);
  int k = 0;
  auto t = [&] { return (k++) * 1e-3; };
  // GIVEN the wheel on segment 0, then an arc (alpha between), then segment 1 where the
  // estimate takes 300 ms to come within 2 deg, then segment 2 where it takes 120 ms
  for (int i = 0; i < 100; ++i) acc.add(row(t(), 0.0, 0.0));
  for (int i = 0; i < 50; ++i) acc.add(row(t(), 0.1, 0.0));
  for (int i = 0; i < 300; ++i) acc.add(row(t(), 0.2, 0.0));
  for (int i = 0; i < 100; ++i) acc.add(row(t(), 0.2, 0.2));
  for (int i = 0; i < 120; ++i) acc.add(row(t(), -0.1, 0.2));
  for (int i = 0; i < 100; ++i) acc.add(row(t(), -0.1, -0.1));
  const RunMetrics m = acc.finish("s", "c", false);
  CHECK(m.slope_settle_max_s == doctest::Approx(0.300));
}

TEST_CASE("slope_settle_max_s: an estimate still off at the end counts until the end") {
  MetricsAccumulator::Params p;
  p.start_window_s = 0.0;
  p.segment_slopes_rad = {0.0, 0.3};
  MetricsAccumulator acc(p);
  int k = 0;
  for (int i = 0; i < 100; ++i, ++k) acc.add(row(k * 1e-3, 0.0, 0.0));
  for (int i = 0; i < 700; ++i, ++k) acc.add(row(k * 1e-3, 0.3, 0.0));
  CHECK(acc.finish("s", "c", false).slope_settle_max_s == doctest::Approx(0.699));
}
