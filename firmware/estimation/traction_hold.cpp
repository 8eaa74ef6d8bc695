#include "firmware/estimation/traction_hold.hpp"

#include "firmware/loop/param_checks.hpp"

namespace twip {

const char* TractionHold::Params::validate() const {
  if (!positive_finite(dt_s)) return "dt_s";
  if (!positive_finite(engage_radps)) return "engage_radps";
  return nullptr;
}

}  // namespace twip
