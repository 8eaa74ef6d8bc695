#pragma once
// The physical envelope of a scenario: the range every robot, motor, sensor, terrain and
// run setting must lie in. Outside it the file describes no two-wheeled robot this project
// models (a 1 um wheel, a 1e6 s motor lag, g = 1e9), or a run that cannot be bounded in
// time, so the loader refuses it with the usual one-line error instead of running it.
// README.md "Physical envelope" is this table.

#include <vector>
#include <string>
#include <string_view>

#include "sim_host/scenario/scenario.hpp"

namespace twip::sim {

struct PhysicalRange {
  const char* key;  // dotted scenario key ("robot.m_b"); a number, or an integer count
  double lo;        // inclusive bounds, in the key's unit
  double hi;
  const char* unit;
  const char* why;  // the reason, for the error message and the README
};

// Every range: the parameter table's robot rows and motor torque limit, then the scenario's own.
std::vector<PhysicalRange> physical_envelope();
// The range of `key`; std::logic_error when the table has none (a loader bug).
const PhysicalRange& physical_range(std::string_view key);
bool within(const PhysicalRange& range, double value);
// "must be within [LO, HI] UNIT (WHY)"
std::string range_message(const PhysicalRange& range);

struct EnvelopeViolation {
  std::string key;     // dotted key, "" when every setting is inside the envelope
  std::string reason;  // "VALUE: must be within ..."

  bool ok() const { return key.empty(); }
  std::string text() const { return key + " = " + reason; }
};

// The first setting of `s` outside the envelope. Also checks what depends on the controller
// (a release tilt the supervisor never balances from) and on the firmware (a speed beyond
// its limit), so a run whose controller was changed after loading is checked again.
EnvelopeViolation envelope_violation(const Scenario& s);

}  // namespace twip::sim
