#pragma once
// The one error a scenario file can produce: what() is a single line
// "FILE:LINE: key 'table.key': reason" (or "FILE: reason" when no line applies).

#include <stdexcept>
#include <string>

#include "sim_host/scenario/one_line.hpp"

namespace twip::sim {

class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(const std::string& what) : std::runtime_error(one_line(what)) {}
};

}  // namespace twip::sim
