#pragma once
// The controller a simulated run uses: one of the firmware's kinds (the table in
// firmware/control/controller_kinds.hpp gives the kinds and their names), or none, which
// runs the plant with zero torque. "none" is the simulator's addition on top of the table.
//
// Usage:
//   std::optional<ControllerChoice> c = controller_from_name("lqr-epe");  // nullopt: unknown
//   if (c && c->has_value()) run_firmware(**c);  // *c == kNoController: zero torque
//   controller_name(*c)                          // "lqr-epe"; "none" for kNoController
//
// Every parser of a controller name (scenario files, sweep files, twip-sim and twip-fw
// flags) goes through controller_from_name or firmware_controller_from_name, so each accepts
// a deprecated name (kDeprecatedControllerNames) and prints its note on stderr, once per process.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "firmware/control/controller_kinds.hpp"

namespace twip::sim {

using ControllerChoice = std::optional<ControllerKind>;
inline constexpr ControllerChoice kNoController = std::nullopt;
inline constexpr const char* kNoControllerName = "none";

// The table's name, or "none" for kNoController.
const char* controller_name(ControllerChoice c);
// "none", a table name or a deprecated name (its note on stderr); nullopt for anything else.
std::optional<ControllerChoice> controller_from_name(std::string_view name);
// A table name or a deprecated name (its note on stderr); nullopt for "none" and anything else.
std::optional<ControllerKind> firmware_controller_from_name(std::string_view name);
// "none, lqr, smc, smc-epe, lqr-epe": the names controller_from_name lists in an error.
std::string controller_choice_names();
// The table's kinds in its order: what a study, a sweep and `--controller all` run.
std::vector<ControllerKind> all_controller_kinds();

}  // namespace twip::sim
