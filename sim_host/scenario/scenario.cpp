#include "sim_host/scenario/scenario.hpp"

#include <array>
#include <utility>

namespace twip::sim {

namespace {
constexpr std::array<std::pair<ControllerChoice, const char*>, 5> kNames{{
    {ControllerChoice::kNone, "none"},
    {ControllerChoice::kLqr, "lqr"},
    {ControllerChoice::kSmc, "smc"},
    {ControllerChoice::kSmcEpe, "smc-epe"},
    {ControllerChoice::kLqrEpe, "lqr-epe"},
}};
}  // namespace

const char* controller_name(ControllerChoice c) {
  for (const auto& [choice, name] : kNames)
    if (choice == c) return name;
  return "?";
}

std::optional<ControllerChoice> controller_from_name(std::string_view name) {
  for (const auto& [choice, n] : kNames)
    if (name == n) return choice;
  return std::nullopt;
}

PlantState Scenario::initial_state() const {
  PlantState s;
  s.theta_b = initial.theta_b_rad;
  s.dtheta_b = initial.dtheta_b_radps;
  s.theta_w = 0.0;
  s.dtheta_w = initial.speed_mps / plant.robot.r;
  return s;
}

}  // namespace twip::sim
