#pragma once
// The parameter table: each settable field of FirmwareConfig declared once, with its name,
// unit, range, meaning and how to read and write it. One piece of code walks it for each use:
// the robot-file loader (sim_host), validate(), the parameter store's payload (one word per
// field, in table order), the CAN parameter protocol (a field's index is its position here),
// twip-param's listing and the README's parameter table (generated; a test fails when stale).
//
//   for (const twip::config::ParamField& f : twip::config::param_fields()) ...
//   const twip::config::ParamField* f = twip::config::find_field("robot.m_b");
//   twip::config::SetResult r = twip::config::set_field(config, *f, 31.5f);  // kOk, or why not
//
// Every value travels as a float (the store's and the bus's 32-bit word): integer fields are
// whole numbers below 2^24, which a float holds exactly.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "firmware/config/firmware_config.hpp"

namespace twip::config {

enum class FieldType : uint8_t {
  kReal = 0,     // any float in [min, max]
  kInteger = 1,  // a whole number in [min, max]
  kChoice = 2,   // a whole number in [min, max] naming one of `choices` (comma list, index = value)
  kSign = 3,     // -1 or +1
};

struct ParamField {
  const char* name;     // dotted, as in a robot file: "robot.m_b" is key m_b of [robot]
  const char* unit;     // "kg", "N m", "-" for a pure number
  FieldType type;
  float min;            // inclusive range
  float max;
  const char* meaning;  // one line, for twip-param and the README
  std::string_view choices;  // kChoice: the names of the values 0, 1, ... (", " list); empty otherwise
  float (*get)(const FirmwareConfig&);
  void (*put)(FirmwareConfig&, float);  // no checks: use set_field()
};

std::span<const ParamField> param_fields();
// The number of rows: a stored copy's payload words, a generated robot header's values.
inline constexpr std::size_t kParamCount = 40;
// nullptr when no field has this name.
const ParamField* find_field(std::string_view name);
// The field's position in the table (its CAN parameter index), or -1.
int field_index(std::string_view name);

// The layout id of the table (a CRC-16 of every name and type in order, never 0): a stored
// copy or a peer with another layout is never read as this one.
uint16_t table_schema();

enum class SetResult : uint8_t {
  kOk = 0,
  kNotFinite = 1,    // NaN or infinite
  kOutOfRange = 2,   // outside [min, max]
  kNotInteger = 3,   // an integer, choice or sign field given a fraction
  kNotASign = 4,     // a sign field given anything but -1 or +1
};
const char* to_string(SetResult r);

// Checks `value` against the field alone; the whole config is checked by validate().
SetResult check_field(const ParamField& f, float value);
// check_field, then writes it: a rejected value leaves `c` as it was.
SetResult set_field(FirmwareConfig& c, const ParamField& f, float value);

// "lqr" for value 0 of a choice field; nullptr when the value names no choice.
// `out` receives the name (no allocation: a view into the field's `choices`).
bool choice_name(const ParamField& f, float value, std::string_view& out);
// The value of a choice by its name; false when no choice has it.
bool choice_value(const ParamField& f, std::string_view name, float& value);

// Every field of `c` in table order, and back: the store's payload and a generated robot
// header are this list. from_values() checks each value (check_field) and returns the index
// of the first it refuses, or -1 with every field written.
void to_values(const FirmwareConfig& c, std::span<float, kParamCount> out);
int from_values(FirmwareConfig& c, std::span<const float, kParamCount> values);

}  // namespace twip::config
