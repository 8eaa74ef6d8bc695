#include <doctest/doctest.h>

#include <limits>
#include <string>

#include "firmware/control/wheel_slip_detector.hpp"

using twip::WheelSlipDetector;

TEST_CASE("GIVEN wheels rolling with the body in a turn WHEN their yaw rate agrees with the gyro's to 8 % THEN no slip") {
  WheelSlipDetector slip{WheelSlipDetector::Params{}};
  bool any = false;
  // 0.3 rad/s turn, the wheels read 0.5 / 0.46 of it (the MuJoCo model's narrower track)
  for (int k = 0; k < 2000; ++k) any = any || slip.update(0.3f * 0.5f / 0.46f - 0.3f, true);
  CHECK_FALSE(any);
}

TEST_CASE("GIVEN one tick where the wheels' yaw rate parts from the gyro's WHEN it passes THEN slip is reported for hold_s more") {
  const WheelSlipDetector::Params p;  // 0.15 rad/s, 0.1 s
  WheelSlipDetector slip{p};
  // WHEN an unloaded left wheel spins down: the wheels read 0.5 rad/s of yaw, the gyro 0
  CHECK(slip.update(0.5f, true));
  // THEN the 100 following ticks still report it, the 101st no longer
  int held = 0;
  while (slip.update(0.0f, true) && held < 1000) ++held;
  CHECK(held == 100);
  // AND a disagreement just under the threshold is no slip
  CHECK_FALSE(slip.update(0.14f, true));
}

TEST_CASE("GIVEN invalid rates WHEN they disagree THEN they start no slip; a hold in progress runs down") {
  WheelSlipDetector slip{WheelSlipDetector::Params{}};
  CHECK_FALSE(slip.update(5.0f, false));
  CHECK_FALSE(slip.update(std::numeric_limits<float>::quiet_NaN(), true));
  CHECK(slip.update(5.0f, true));
  CHECK(slip.update(0.0f, false));  // held, 99 ticks to go
  slip.reset();
  CHECK_FALSE(slip.update(0.0f, true));
}

TEST_CASE("GIVEN bad slip detector params WHEN validated THEN the field is named") {
  CHECK(WheelSlipDetector::Params{}.validate() == nullptr);
  WheelSlipDetector::Params p;
  p.dt_s = 0.0f;
  CHECK(std::string(p.validate()) == "dt_s");
  p = {};
  p.threshold_radps = -0.1f;
  CHECK(std::string(p.validate()) == "threshold_radps");
  p = {};
  p.hold_s = std::numeric_limits<float>::infinity();
  CHECK(std::string(p.validate()) == "hold_s");
}
