#include "firmware/control/speed_ring.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>

using twip::SpeedRing;

namespace {

constexpr float kPi = 3.14159265f;

SpeedRing::Params at_1khz() {
  SpeedRing::Params p;
  p.dt_s = 0.001f;
  return p;
}

// Feeds `seconds` of a speed error f(t) and returns the last authority.
template <typename F>
float feed(SpeedRing& ring, float t0_s, float seconds, F f) {
  float a = ring.authority();
  const int n = static_cast<int>(std::lround(seconds / 0.001f));
  for (int k = 0; k < n; ++k) a = ring.update(f(t0_s + 0.001f * static_cast<float>(k)), false);
  return a;
}

}  // namespace

TEST_CASE("GIVEN the speed errors a ground gives (a constant 0.3 m/s, a 0.2 Hz swing of 0.4 m/s) THEN the authority "
          "stays 1") {
  SpeedRing constant(at_1khz());
  CHECK(feed(constant, 0.0f, 20.0f, [](float) { return 0.3f; }) == doctest::Approx(1.0f));
  SpeedRing slow(at_1khz());
  const float a = feed(slow, 0.0f, 20.0f, [](float t) { return 0.4f * std::sin(2.0f * kPi * 0.2f * t); });
  MESSAGE("0.2 Hz: band rms " << slow.rms_mps() << " m/s, authority " << a);
  CHECK(a > 0.99f);
}

TEST_CASE("GIVEN the lighter body's ringing (2.7 Hz, 0.4 m/s) WHEN it lasts 6 s THEN the authority is under 5 %; WHEN "
          "it stops THEN the authority comes back within 10 s") {
  SpeedRing ring(at_1khz());
  const float a = feed(ring, 0.0f, 6.0f, [](float t) { return 0.4f * std::sin(2.0f * kPi * 2.7f * t); });
  MESSAGE("2.7 Hz: band rms " << ring.rms_mps() << " m/s, authority " << a);
  CHECK(ring.rms_mps() > 0.2f);
  CHECK(a < 0.05f);
  CHECK(feed(ring, 6.0f, 10.0f, [](float) { return 0.0f; }) > 0.9f);
}

TEST_CASE("GIVEN a corner's transient (0.6 s of 3 Hz at 0.3 m/s, then quiet) THEN the authority never drops below one "
          "half") {
  SpeedRing ring(at_1khz());
  float lowest = 1.0f;
  for (int k = 0; k < 5000; ++k) {
    const float t = 0.001f * static_cast<float>(k);
    const float v = t < 0.6f ? 0.3f * std::sin(2.0f * kPi * 3.0f * t) : 0.0f;
    lowest = std::fmin(lowest, ring.update(v, false));
  }
  MESSAGE("corner: lowest authority " << lowest);
  CHECK(lowest > 0.5f);
}

TEST_CASE("the hold restarts the filters from the speed error as it is; a non-finite speed error changes nothing") {
  SpeedRing ring(at_1khz());
  feed(ring, 0.0f, 6.0f, [](float t) { return 0.4f * std::sin(2.0f * kPi * 2.7f * t); });
  const float rung = ring.authority();
  CHECK(ring.update(NAN, false) == rung);
  CHECK(ring.update(0.25f, true) == 1.0f);
  CHECK(ring.rms_mps() == 0.0f);
  // released at the speed error it held: no step into the band
  CHECK(ring.update(0.25f, false) == 1.0f);
  CHECK(ring.rms_mps() == 0.0f);
}

TEST_CASE("SpeedRing::Params::validate names the bad field") {
  SpeedRing::Params p;
  CHECK(p.validate() == nullptr);
  p.high_s = p.low_s;  // an empty band
  CHECK(std::string(p.validate()) == "high_s");
  p = SpeedRing::Params{};
  p.low_s = 0.0f;
  CHECK(std::string(p.validate()) == "low_s");
  p = SpeedRing::Params{};
  p.window_s = NAN;
  CHECK(std::string(p.validate()) == "window_s");
  p = SpeedRing::Params{};
  p.ring_mps = -0.1f;
  CHECK(std::string(p.validate()) == "ring_mps");
  p = SpeedRing::Params{};
  p.dt_s = 0.0f;
  CHECK(std::string(p.validate()) == "dt_s");
}
