#pragma once
// The value checks every Params::validate() makes: a period, time constant, gain or limit that
// must be a number above zero (or at least zero). NaN fails both.
//
//   if (!positive_finite(dt_s)) return "dt_s";

#include <cmath>

namespace twip {

inline bool positive_finite(float v) { return v > 0.0f && std::isfinite(v); }
inline bool non_negative_finite(float v) { return v >= 0.0f && std::isfinite(v); }

}  // namespace twip
