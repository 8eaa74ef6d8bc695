#pragma once
// --odrive 0.5|0.6: the ODrive firmware generation of the wheel drivers (twip-fw speaks it,
// twip-plant emulates it). Anything else is the program's usage error naming the choices.

#include <string>

#include "firmware/protocol/odrive_cansimple.hpp"

namespace twip::platform {

template <typename UsageError>
protocol::odrive::Generation flag_odrive(const std::string& flag, const std::string& text) {
  if (text == "0.5") return protocol::odrive::Generation::k05;
  if (text == "0.6") return protocol::odrive::Generation::k06;
  throw UsageError(flag + ": '" + text + "' is not an ODrive firmware generation (expected 0.5 or 0.6)");
}

}  // namespace twip::platform
