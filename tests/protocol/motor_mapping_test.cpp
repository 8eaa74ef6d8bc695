#include <doctest/doctest.h>

#include <climits>
#include <cmath>
#include <string>

#include "firmware/protocol/can_id_map.hpp"
#include "firmware/protocol/motor_mapping.hpp"
#include "firmware/protocol/odrive_cansimple.hpp"

using namespace twip::protocol;

namespace {
constexpr float kTwoPi = 6.28318530717958647692f;
}

TEST_CASE("the two motors face each other: forward on both wheels is opposite on the bus") {
  // GIVEN the default mounting (right motor mirrored), direct drive
  const MotorParams left = left_motor_defaults();
  const MotorParams right = right_motor_defaults();
  // WHEN both wheels are asked for +2 Nm forward
  // THEN the left driver gets +2 Nm and the right driver -2 Nm
  CHECK(motor_torque_from_wheel(left, 2.0f) == 2.0f);
  CHECK(motor_torque_from_wheel(right, 2.0f) == -2.0f);
  // AND a motor turning at +1 turn/s is the left wheel going forward, the right one backward
  CHECK(wheel_rate_from_motor(left, 1.0f) == doctest::Approx(kTwoPi).epsilon(1e-7));
  CHECK(wheel_rate_from_motor(right, 1.0f) == doctest::Approx(-kTwoPi).epsilon(1e-7));
}

TEST_CASE("a gearbox multiplies torque and divides speed by its ratio") {
  MotorParams p = right_motor_defaults();
  p.gear_ratio = 2.5f;
  // 2 Nm at the wheel needs 0.8 Nm at the motor (mirrored: -0.8)
  CHECK(motor_torque_from_wheel(p, 2.0f) == doctest::Approx(-0.8f).epsilon(1e-6));
  CHECK(wheel_torque_from_motor(p, -0.8f) == doctest::Approx(2.0f).epsilon(1e-6));
  // 2.5 motor turns per second is one wheel turn per second
  CHECK(wheel_rate_from_motor(p, 2.5f) == doctest::Approx(-kTwoPi).epsilon(1e-6));
  CHECK(motor_rate_from_wheel(p, -kTwoPi) == doctest::Approx(2.5f).epsilon(1e-6));
  CHECK(wheel_counts_per_rev(p) == 8192.0f * 2.5f);
}

TEST_CASE("encoder counts keep full resolution and wrap like the counter") {
  const MotorParams left = left_motor_defaults();
  const MotorParams right = right_motor_defaults();
  CHECK(wheel_count_from_motor(left, 12345) == 12345);
  CHECK(wheel_count_from_motor(right, 12345) == -12345);
  CHECK(motor_count_from_wheel(right, wheel_count_from_motor(right, -77)) == -77);
  // INT32_MIN is its own negation modulo 2^32 (no signed overflow)
  CHECK(wheel_count_from_motor(right, INT32_MIN) == INT32_MIN);
  CHECK(wheel_count_from_motor(right, INT32_MAX) == -INT32_MAX);
}

TEST_CASE("a driver's count and velocity become a fresh wheel sample in the wheel's forward sense") {
  const twip::WheelSample w = wheel_sample_from_motor(right_motor_defaults(), 4096, 0.5f);
  CHECK(w.count == -4096);
  CHECK(w.velocity_radps == wheel_rate_from_motor(right_motor_defaults(), 0.5f));
  CHECK(w.velocity_radps < 0.0f);
  CHECK(w.fresh);
  CHECK_FALSE(w.driver_fault);
}

TEST_CASE("validate names the first bad field") {
  CHECK(left_motor_defaults().validate() == nullptr);
  CHECK(right_motor_defaults().validate() == nullptr);
  MotorParams p;
  p.node_id = kMaxMotorNodeId + 1;
  CHECK(std::string(p.validate()) == "node_id");
  p = {};
  p.gear_ratio = 0.0f;
  CHECK(std::string(p.validate()) == "gear_ratio");
  p.gear_ratio = NAN;
  CHECK(std::string(p.validate()) == "gear_ratio");
  p = {};
  p.direction = 0;
  CHECK(std::string(p.validate()) == "direction");
  p = {};
  p.encoder_cpr = 0;
  CHECK(std::string(p.validate()) == "encoder_cpr");
}

TEST_CASE("every valid motor node stays below the project ids") {
  // the highest id of the highest allowed node is below SYNC, the first project id
  CHECK(odrive::frame_id(kMaxMotorNodeId, static_cast<odrive::Cmd>(0x1F)) < kSyncId);
  CHECK(kLeftMotorNodeId != kRightMotorNodeId);
}

TEST_CASE("an ODrive 0.6 position (float32 turns) gives back the count it stands for while |count| < 2^22") {
  MotorParams p;
  for (int32_t cpr : {8192, 4000, 1000}) {
    p.encoder_cpr = cpr;
    CAPTURE(cpr);
    for (int32_t count : {0, 1, -1, 4095, -4097, 123457, -987653, (1 << 22) - 1, -(1 << 22) + 1}) {
      CAPTURE(count);
      CHECK(motor_count_from_pos_turns(p, motor_pos_turns_from_count(p, count)) == count);
    }
  }
}

TEST_CASE("an ODrive 0.6 position beyond the int32 count range wraps like a counter, and NaN gives 0") {
  MotorParams p;  // 8192 counts per turn
  // 2^31 counts = 262144 turns wraps to INT32_MIN; -1 turn is -8192
  CHECK(motor_count_from_pos_turns(p, 262144.0f) == INT32_MIN);
  CHECK(motor_count_from_pos_turns(p, -1.0f) == -8192);
  CHECK(motor_count_from_pos_turns(p, 524288.0f) == 0);
  CHECK(motor_count_from_pos_turns(p, NAN) == 0);
  CHECK(motor_count_from_pos_turns(p, INFINITY) == 0);
}
