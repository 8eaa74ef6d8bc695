#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "firmware/control/torque_allocator.hpp"

using twip::TorqueAllocation;
using twip::TorqueAllocator;

namespace {
// Run long enough for the 1 N m/tick slew limit to settle.
TorqueAllocation settle(TorqueAllocator& a, float tau, float yaw = 0.0f) {
  TorqueAllocation out;
  for (int i = 0; i < 100; ++i) out = a.update(tau, yaw);
  return out;
}
}  // namespace

TEST_CASE("the planar torque is split equally, the yaw difference goes right minus left") {
  TorqueAllocator a{TorqueAllocator::Params{}};
  auto out = settle(a, 10.0f);
  CHECK(out.torque_nm[0] == 5.0f);
  CHECK(out.torque_nm[1] == 5.0f);
  CHECK(out.tau_nm == 10.0f);
  CHECK_FALSE(out.saturated());
  out = settle(a, 10.0f, 4.0f);
  CHECK(out.torque_nm[0] == 3.0f);
  CHECK(out.torque_nm[1] == 7.0f);
  CHECK(out.tau_nm == 10.0f);
}

TEST_CASE("each motor saturates at 19 N m and the flag is raised") {
  TorqueAllocator a{TorqueAllocator::Params{}};
  auto out = settle(a, 50.0f);
  CHECK(out.torque_nm[0] == 19.0f);
  CHECK(out.torque_nm[1] == 19.0f);
  CHECK(out.tau_nm == 38.0f);
  CHECK(out.clipped);
  CHECK(out.saturated());
  out = settle(a, -50.0f);
  CHECK(out.tau_nm == -38.0f);
}

TEST_CASE("balance has priority over yaw: yaw only gets the headroom left") {
  TorqueAllocator a{TorqueAllocator::Params{}};
  const auto out = settle(a, 36.0f, 10.0f);
  CHECK(out.tau_nm == doctest::Approx(36.0f));
  CHECK(out.torque_nm[0] == doctest::Approx(17.0f));
  CHECK(out.torque_nm[1] == doctest::Approx(19.0f));
  CHECK(out.clipped);
}

TEST_CASE("the slew limit rate-limits a torque step and flags it") {
  TorqueAllocator a{TorqueAllocator::Params{}};  // 1000 N m/s at 1 kHz: 1 N m per tick
  auto out = a.update(10.0f);
  CHECK(out.torque_nm[0] == doctest::Approx(1.0f));
  CHECK(out.slew_limited);
  CHECK(out.saturated());
  for (int i = 1; i < 5; ++i) out = a.update(10.0f);
  CHECK(out.torque_nm[0] == doctest::Approx(5.0f));
  out = a.update(10.0f);
  CHECK(out.torque_nm[0] == doctest::Approx(5.0f));  // reached: 5 N m per motor
  CHECK_FALSE(out.saturated());
  out = a.update(-10.0f);
  CHECK(out.torque_nm[0] == doctest::Approx(4.0f));
}

TEST_CASE("a NaN or infinite demand gives zero torque at once and the flag") {
  TorqueAllocator a{TorqueAllocator::Params{}};
  settle(a, 20.0f);
  auto out = a.update(NAN);
  CHECK(out.torque_nm[0] == 0.0f);
  CHECK(out.torque_nm[1] == 0.0f);
  CHECK(out.tau_nm == 0.0f);
  CHECK(out.nonfinite_input);
  CHECK(out.saturated());
  out = a.update(1.0f, INFINITY);
  CHECK(out.nonfinite_input);
  CHECK(out.tau_nm == 0.0f);
  // and the next good demand ramps from zero
  out = a.update(20.0f);
  CHECK(out.torque_nm[0] == doctest::Approx(1.0f));
}

TEST_CASE("reset() restarts the slew ramp from zero") {
  TorqueAllocator a{TorqueAllocator::Params{}};
  settle(a, 20.0f);
  a.reset();
  CHECK(a.update(20.0f).torque_nm[1] == doctest::Approx(1.0f));
}

TEST_CASE("bad TorqueAllocator parameters are named by validate()") {
  TorqueAllocator::Params p;
  CHECK(p.validate() == nullptr);
  p.max_torque_nm = -1.0f;
  CHECK(std::string(p.validate()) == "max_torque_nm");
  p = {};
  p.slew_nmps = NAN;
  CHECK(std::string(p.validate()) == "slew_nmps");
  p = {};
  p.dt_s = INFINITY;
  CHECK(std::string(p.validate()) == "dt_s");
}

TEST_CASE("a clipped yaw difference leaves the planar torque intact: not a planar saturation") {
  // GIVEN a planar demand that fits and a yaw difference beyond the headroom left
  TorqueAllocator a{TorqueAllocator::Params{}};
  const auto out = settle(a, 30.0f, 20.0f);
  // THEN the planar torque is all there, the difference got the 8 N m left, and only the
  // yaw clip is flagged (the slope EKF and the controllers keep running)
  CHECK(out.tau_nm == doctest::Approx(30.0f));
  CHECK(out.torque_nm[1] - out.torque_nm[0] == doctest::Approx(8.0f));
  CHECK(out.yaw_clipped);
  CHECK_FALSE(out.tau_clipped);
  CHECK_FALSE(out.planar_saturated());
  CHECK(out.saturated());
  // AND a planar demand beyond the budget is a planar saturation
  const auto over = settle(a, 50.0f, 0.0f);
  CHECK(over.tau_clipped);
  CHECK(over.planar_saturated());
}
