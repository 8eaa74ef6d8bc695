#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "firmware/control/reference_generator.hpp"

using twip::Command;
using twip::Reference;
using twip::ReferenceGenerator;
using twip::ReferenceMode;

namespace {

constexpr float kDt = 0.001f;
constexpr float kAccel = 1.0f;  // default max_accel_mps2
// The ramp's acceleration is a velocity difference over dt in float: allow its rounding.
constexpr float kAccelTol = 1e-3f;

Command velocity(float v) {
  Command c;
  c.reference = ReferenceMode::kVelocity;
  c.target_speed_mps = v;
  return c;
}

}  // namespace

TEST_CASE("a run starts at the measured position, at rest, and ramps to speed under the limit") {
  ReferenceGenerator gen{ReferenceGenerator::Params{}};
  gen.reset(1.25f);
  Reference r = gen.update(velocity(0.3f));
  // THEN the first tick is at the measured position (moved by only half a tick of ramp)
  CHECK(r.pos_m == doctest::Approx(1.25).epsilon(1e-6));
  CHECK(r.vel_mps == doctest::Approx(kAccel * kDt));
  float max_acc = 0.0f;
  for (int i = 1; i < 10000; ++i) {
    r = gen.update(velocity(0.3f));
    max_acc = std::fmax(max_acc, std::fabs(r.acc_mps2));
  }
  // AND after 10 s it cruises at 0.3 m/s, the ramp never exceeded 1 m/s^2, and the position
  // is the exact integral 1.25 + 0.3 * 10 - 0.3^2 / (2 * 1) (float, Kahan-summed)
  CHECK(r.vel_mps == doctest::Approx(0.3));
  CHECK(r.acc_mps2 == doctest::Approx(0.0));
  CHECK(max_acc <= kAccel + kAccelTol);
  CHECK(r.pos_m == doctest::Approx(1.25 + 3.0 - 0.045).epsilon(2e-6));
}

TEST_CASE("speed demands beyond max_speed_mps are clipped") {
  ReferenceGenerator gen{ReferenceGenerator::Params{}};
  gen.reset(0.0f);
  Reference r;
  for (int i = 0; i < 3000; ++i) r = gen.update(velocity(-5.0f));
  CHECK(r.vel_mps == doctest::Approx(-1.0));
}

TEST_CASE("a position move is a trapezoid that stops on the target without overshoot") {
  for (const float target : {2.0f, -0.7f, 0.01f}) {
    CAPTURE(target);
    ReferenceGenerator gen{ReferenceGenerator::Params{}};
    gen.reset(0.5f);
    Command c;
    c.reference = ReferenceMode::kPosition;
    c.target_pos_m = target;
    c.target_speed_mps = 0.4f;  // cruise speed
    const float dir = target > 0.5f ? 1.0f : -1.0f;
    float max_speed = 0.0f;
    float max_acc = 0.0f;
    float overshoot = 0.0f;
    Reference r;
    for (int i = 0; i < 10000; ++i) {
      r = gen.update(c);
      max_speed = std::fmax(max_speed, std::fabs(r.vel_mps));
      max_acc = std::fmax(max_acc, std::fabs(r.acc_mps2));
      overshoot = std::fmax(overshoot, dir * (r.pos_m - target));
    }
    CHECK(max_speed <= 0.4f + 1e-6f);
    CHECK(max_acc <= kAccel + kAccelTol);
    CHECK(overshoot < 1e-5f);  // float resolution of a metre-scale position is ~1e-7 m
    CHECK(r.pos_m == doctest::Approx(target).epsilon(1e-5));
    CHECK(std::fabs(r.vel_mps) < 1e-3f);
  }
}

TEST_CASE("a remote command is followed while fresh and decays to zero after the timeout") {
  ReferenceGenerator gen{ReferenceGenerator::Params{}};
  gen.reset(0.0f);
  Command c;
  c.reference = ReferenceMode::kRemote;
  c.remote_speed_mps = 0.5f;
  Reference r;
  // GIVEN a fresh command every 100 ms for 2 s
  for (int i = 0; i < 2000; ++i) {
    c.remote_fresh = (i % 100) == 0;
    r = gen.update(c);
  }
  CHECK(r.vel_mps == doctest::Approx(0.5));
  // WHEN the commands stop (the last came at 1.9 s): the speed is held until the 0.3 s
  // timeout, i.e. still at 2.15 s ...
  c.remote_fresh = false;
  for (int i = 0; i < 150; ++i) r = gen.update(c);
  CHECK(r.vel_mps == doctest::Approx(0.5));
  // ... then decays to zero under the acceleration limit (0.5 m/s in 0.5 s)
  float max_acc = 0.0f;
  for (int i = 0; i < 700; ++i) {
    r = gen.update(c);
    max_acc = std::fmax(max_acc, std::fabs(r.acc_mps2));
  }
  CHECK(r.vel_mps == 0.0f);
  CHECK(max_acc <= kAccel + kAccelTol);
}

TEST_CASE("switching to remote mode with a stale command does not move the robot") {
  ReferenceGenerator gen{ReferenceGenerator::Params{}};
  gen.reset(0.0f);
  Command c;
  c.reference = ReferenceMode::kVelocity;
  c.remote_speed_mps = 0.8f;
  c.remote_fresh = true;
  gen.update(c);  // a remote command arrives while in velocity mode
  c.remote_fresh = false;
  for (int i = 0; i < 1000; ++i) gen.update(c);  // 1 s later: it is stale
  c.reference = ReferenceMode::kRemote;
  Reference r;
  for (int i = 0; i < 100; ++i) r = gen.update(c);
  CHECK(r.vel_mps == 0.0f);
}

TEST_CASE("non-finite targets are rejected and treated as stop") {
  ReferenceGenerator gen{ReferenceGenerator::Params{}};
  gen.reset(0.0f);
  Reference r;
  for (int i = 0; i < 500; ++i) r = gen.update(velocity(0.3f));
  r = gen.update(velocity(NAN));
  CHECK(r.input_rejected);
  CHECK(std::isfinite(r.pos_m));
  CHECK(r.vel_mps < 0.3f);  // decelerating toward 0 under the limit
  CHECK(r.acc_mps2 == doctest::Approx(-kAccel).epsilon(kAccelTol));
  Command c;
  c.reference = ReferenceMode::kPosition;
  c.target_pos_m = INFINITY;
  CHECK(gen.update(c).input_rejected);
  c.reference = static_cast<ReferenceMode>(9);
  CHECK(gen.update(c).input_rejected);
}

TEST_CASE("bad ReferenceGenerator parameters are named by validate()") {
  ReferenceGenerator::Params p;
  CHECK(p.validate() == nullptr);
  CHECK(p.dt_s == doctest::Approx(1.0 / TWIP_CONTROL_RATE_HZ));
  p.max_accel_mps2 = 0.0f;
  CHECK(std::string(p.validate()) == "max_accel_mps2");
  p = {};
  p.max_speed_mps = NAN;
  CHECK(std::string(p.validate()) == "max_speed_mps");
  p = {};
  p.remote_timeout_s = -1.0f;
  CHECK(std::string(p.validate()) == "remote_timeout_s");
  p = {};
  p.dt_s = 0.0f;
  CHECK(std::string(p.validate()) == "dt_s");
}

TEST_CASE("the yaw-rate reference ramps to its target at its own acceleration limit") {
  // GIVEN a velocity command that also asks for 0.5 rad/s of yaw
  ReferenceGenerator gen{ReferenceGenerator::Params{}};
  gen.reset(0.0f);
  Command c;
  c.target_speed_mps = 0.3f;
  c.target_yaw_rate_radps = 0.5f;
  // WHEN 0.1 s passes: THEN it has climbed at 4 rad/s^2, independently of the speed's 1 m/s^2
  Reference r{};
  for (int i = 0; i < 100; ++i) r = gen.update(c);
  CHECK(r.yaw_rate_radps == doctest::Approx(0.4f).epsilon(1e-3));
  CHECK(r.yaw_accel_radps2 == doctest::Approx(4.0f).epsilon(1e-3));
  CHECK(r.vel_mps == doctest::Approx(0.1f).epsilon(1e-3));
  // AND it settles on the target with no overshoot, and the target is clamped to the limit
  for (int i = 0; i < 100; ++i) r = gen.update(c);
  CHECK(r.yaw_rate_radps == 0.5f);
  CHECK(r.yaw_accel_radps2 == 0.0f);
  c.target_yaw_rate_radps = -10.0f;
  for (int i = 0; i < 1000; ++i) r = gen.update(c);
  CHECK(r.yaw_rate_radps == -2.0f);
}

TEST_CASE("a remote yaw rate is followed while fresh and ramps to 0 on timeout") {
  ReferenceGenerator gen{ReferenceGenerator::Params{}};
  gen.reset(0.0f);
  Command c;
  c.reference = ReferenceMode::kRemote;
  c.target_yaw_rate_radps = 1.0f;  // ignored in kRemote
  c.remote_yaw_rate_radps = -0.3f;
  c.remote_fresh = true;
  Reference r = gen.update(c);
  c.remote_fresh = false;
  for (int i = 0; i < 200; ++i) r = gen.update(c);
  CHECK(r.yaw_rate_radps == doctest::Approx(-0.3f));
  // WHEN no command arrives for longer than the timeout: THEN it is back at 0
  for (int i = 0; i < 500; ++i) r = gen.update(c);
  CHECK(r.yaw_rate_radps == 0.0f);
}

TEST_CASE("a non-finite yaw-rate target is rejected and treated as no turn") {
  ReferenceGenerator gen{ReferenceGenerator::Params{}};
  gen.reset(0.0f);
  Command c;
  c.target_yaw_rate_radps = NAN;
  const Reference r = gen.update(c);
  CHECK(r.input_rejected);
  CHECK(r.yaw_rate_radps == 0.0f);
  ReferenceGenerator::Params p;
  p.max_yaw_accel_radps2 = 0.0f;
  CHECK(std::string(p.validate()) == "max_yaw_accel_radps2");
}
