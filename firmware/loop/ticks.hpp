#pragma once
// Durations are held in seconds and turned into ticks of the loop's dt once, where the
// component that counts them is built (Supervisor, SlopeEkf, CanSimpleMotors, CanTelemetry):
// the same seconds at any control rate.
//
//   const uint32_t n = twip::ticks_of(0.3f, dt_s);  // 300 at 1 kHz, 150 at 500 Hz
//   if (n == 0) return "heartbeat_timeout_s";        // under half a tick (or not a duration)

#include <cmath>
#include <cstdint>

namespace twip {

// duration_s in ticks of dt_s, to the nearest tick; 0 for a duration under half a tick, a
// negative or non-finite one, or one beyond 2^31 ticks.
inline uint32_t ticks_of(float duration_s, float dt_s) {
  const float n = duration_s / dt_s;
  return n >= 0.5f && n < 2147483648.0f ? static_cast<uint32_t>(std::lround(n)) : 0u;
}

// duration_s is a whole number of ticks of dt_s, to a thousandth of a tick (the float
// quotient of 0.02 / 0.001 is not exactly 20).
inline bool whole_ticks(float duration_s, float dt_s) {
  const float n = duration_s / dt_s;
  return std::isfinite(n) && std::fabs(n - std::nearbyint(n)) <= 1e-3f;
}

}  // namespace twip
