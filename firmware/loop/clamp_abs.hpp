#pragma once
// |v| clipped to `limit` (limit >= 0), by comparisons: fminf / fmaxf are library calls on the
// Cortex-M4. NaN passes through unchanged (every comparison with it is false).
//
//   const float e = clamp_abs(pos_ref - pos, e_max);   // in [-e_max, e_max]

namespace twip {

inline float clamp_abs(float v, float limit) { return v > limit ? limit : (v < -limit ? -limit : v); }

}  // namespace twip
