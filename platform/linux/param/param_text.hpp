#pragma once
// The parameter table as text, for twip-param: a value as a person writes it (a choice by
// name, whole numbers without a point), and the robot-file TOML of `dump` / `load`: each
// dotted name split at its last dot into a table and a key ("motor.left.node_id" is
// node_id = 1 under [motor.left]), tables in the parameter table's order.

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "firmware/config/param_table.hpp"

namespace twip::platform {

// One line: "FILE:LINE: key 'NAME': REASON" (or "FILE: ..." without a line).
class ParamFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "smc-epe" for a choice, "8192" for an integer or sign, the shortest text that reads back
// as the same float for a real.
std::string format_value(const config::ParamField& f, float value);
// A choice by name or number, else a number; false when `text` is neither (no range check:
// the firmware answers that with its reason).
bool parse_value(const config::ParamField& f, std::string_view text, float& value);

// Every field's value (table order, values.size() == param_fields().size()) as robot-file TOML.
std::string dump_toml(std::span<const float> values, uint16_t schema);

struct FieldValue {
  int index = -1;  // in the parameter table
  float value = 0.0f;
};
// The fields a robot-file TOML text sets, each checked against its row (name known, type,
// range); throws ParamFileError on the first bad one. `path` names the file in errors.
std::vector<FieldValue> read_toml(const std::string& text, const std::string& path);

}  // namespace twip::platform
