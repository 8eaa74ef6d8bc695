#pragma once
// The balancing controller kinds, one row each {kind, name, what it is}: the one list the
// firmware's Controllers dispatch, the scenario loader, twip-sim, twip-fw, the PIL image, the
// study, the sweeps and the benchmarks take their kinds and names from. Header only, no
// allocation (the board uses it too).
//
// Usage:
//   for (const twip::ControllerKindRow& row : twip::kControllerKinds) use(row.kind, row.name);
//   std::optional<twip::ControllerKind> k = twip::controller_kind_from_name("lqr-epe");
//   const char* name = twip::controller_kind_name(twip::ControllerKind::kSmcEpe);  // "smc-epe"
//   "expected one of " + std::string(twip::kControllerKindNames)  // "lqr, smc, smc-epe, lqr-epe"
//
// To add a kind: a value here and its row in kControllerKinds, then its class in Controllers
// (controllers.hpp: a member, its Params, a case in update(); the compiler flags the missing
// case), and its row in README.md's "Controller kinds". tests/kinds/controller_kinds_test.cpp
// checks every consumer against this table.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace twip {

// The numbers are fixed (FirmwareAppParams::drive holds one; keep them when adding a kind).
enum class ControllerKind : uint8_t { kLqr = 0, kSmc = 1, kSmcEpe = 2, kLqrEpe = 3 };

struct ControllerKindRow {
  ControllerKind kind;
  const char* name;  // the CLI, scenario-file and report name
  const char* what;  // what the law is, one line
};

inline constexpr auto kControllerKinds = std::to_array<ControllerKindRow>({
    {ControllerKind::kLqr, "lqr", "the paper's baseline (eq 28-29): LQR state feedback, no slope model"},
    {ControllerKind::kSmc, "smc", "the paper's sliding-mode law (eq 17-18), upright reference, no slope model"},
    {ControllerKind::kSmcEpe, "smc-epe",
     "the paper's proposed law: SMC leaning to the EPE equilibrium pitch (eq 27), the slope EKF's estimate in its model"},
    {ControllerKind::kLqrEpe, "lqr-epe",
     "LQR feedback around the EPE equilibrium, the slope torque from a wheel disturbance observer, a learnt lean scale and offset and a lean lead"},
});

// A name a kind had before: still accepted where a name is parsed, with `note` on the host's
// stderr. Never listed among the names.
struct DeprecatedControllerName {
  const char* name;
  ControllerKind kind;
  const char* note;  // one line
};

inline constexpr auto kDeprecatedControllerNames = std::to_array<DeprecatedControllerName>({
    {"smc-epe-plus", ControllerKind::kLqrEpe, "smc-epe-plus is deprecated: use lqr-epe"},
});

// The row of a kind; nullptr for a number outside the table (a corrupt parameter).
constexpr const ControllerKindRow* controller_kind_row(ControllerKind kind) {
  for (const ControllerKindRow& row : kControllerKinds)
    if (row.kind == kind) return &row;
  return nullptr;
}

constexpr bool is_controller_kind(ControllerKind kind) { return controller_kind_row(kind) != nullptr; }

// The table's name of a kind; "?" for a number outside the table.
constexpr const char* controller_kind_name(ControllerKind kind) {
  const ControllerKindRow* row = controller_kind_row(kind);
  return row != nullptr ? row->name : "?";
}

// A table name's kind (deprecated names are not table names: deprecated_controller_name).
constexpr std::optional<ControllerKind> controller_kind_from_name(std::string_view name) {
  for (const ControllerKindRow& row : kControllerKinds)
    if (name == row.name) return row.kind;
  return std::nullopt;
}

// The deprecated name's row, or nullptr when `name` is not a deprecated name.
constexpr const DeprecatedControllerName* deprecated_controller_name(std::string_view name) {
  for (const DeprecatedControllerName& old : kDeprecatedControllerNames)
    if (name == old.name) return &old;
  return nullptr;
}

namespace controller_kinds_detail {

constexpr std::size_t joined_size(std::string_view separator) {
  std::size_t n = separator.size() * (kControllerKinds.size() - 1);
  for (const ControllerKindRow& row : kControllerKinds) n += std::string_view(row.name).size();
  return n;
}

// The table's names joined by a separator, in a fixed array (no terminating zero).
template <std::size_t N>
constexpr std::array<char, N> joined(std::string_view separator) {
  std::array<char, N> out{};
  std::size_t at = 0;
  for (std::size_t i = 0; i < kControllerKinds.size(); ++i) {
    const std::string_view part = i == 0 ? std::string_view{} : separator;
    for (const char c : part) out[at++] = c;
    for (const char c : std::string_view(kControllerKinds[i].name)) out[at++] = c;
  }
  return out;
}

inline constexpr auto kCommaList = joined<joined_size(", ")>(", ");
inline constexpr auto kBarList = joined<joined_size("|")>("|");

}  // namespace controller_kinds_detail

// "lqr, smc, smc-epe, lqr-epe": the names for an error message.
inline constexpr std::string_view kControllerKindNames{controller_kinds_detail::kCommaList.data(),
                                                       controller_kinds_detail::kCommaList.size()};
// "lqr|smc|smc-epe|lqr-epe": the names for a usage line.
inline constexpr std::string_view kControllerKindChoices{controller_kinds_detail::kBarList.data(),
                                                         controller_kinds_detail::kBarList.size()};

}  // namespace twip
