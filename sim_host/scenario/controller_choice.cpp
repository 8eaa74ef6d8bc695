#include "sim_host/scenario/controller_choice.hpp"

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdio>
#include <utility>

namespace twip::sim {

namespace {

// The kind of a deprecated name, its note written the first time this process meets it.
std::optional<ControllerKind> deprecated_kind(std::string_view name) {
  static std::array<std::atomic<bool>, kDeprecatedControllerNames.size()> noted{};
  for (std::size_t i = 0; i < kDeprecatedControllerNames.size(); ++i) {
    const DeprecatedControllerName& old = kDeprecatedControllerNames[i];
    if (name != old.name) continue;
    if (!noted[i].exchange(true)) std::fprintf(stderr, "%s\n", old.note);
    return old.kind;
  }
  return std::nullopt;
}

}  // namespace

const char* controller_name(ControllerChoice c) { return c ? controller_kind_name(*c) : kNoControllerName; }

std::optional<ControllerChoice> controller_from_name(std::string_view name) {
  // in_place: the outer optional says "known", the inner one "a firmware kind".
  if (name == kNoControllerName) return std::optional<ControllerChoice>(std::in_place, kNoController);
  if (const std::optional<ControllerKind> kind = firmware_controller_from_name(name))
    return std::optional<ControllerChoice>(std::in_place, *kind);
  return std::nullopt;
}

std::optional<ControllerKind> firmware_controller_from_name(std::string_view name) {
  if (const std::optional<ControllerKind> kind = controller_kind_from_name(name)) return kind;
  return deprecated_kind(name);
}

std::string controller_choice_names() { return std::string(kNoControllerName) + ", " + std::string(kControllerKindNames); }

std::vector<ControllerKind> all_controller_kinds() {
  std::vector<ControllerKind> kinds;
  for (const ControllerKindRow& row : kControllerKinds) kinds.push_back(row.kind);
  return kinds;
}

}  // namespace twip::sim
