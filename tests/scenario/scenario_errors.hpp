#pragma once
// The loader's one-line errors, for the loader tests: what loading a text throws, and the
// check that it names file, line and key.

#include <doctest/doctest.h>

#include <string>

#include "scenario_files.hpp"
#include "sim_host/scenario/scenario_error.hpp"
#include "sim_host/scenario/scenario_loader.hpp"

namespace twip::test {

// what() of the ScenarioError that loading `text` throws, or "" when it loads.
inline std::string error_of(const std::string& name, const std::string& text, std::string* path = nullptr) {
  const std::string p = write_file(name, text);
  if (path) *path = p;
  try {
    sim::load_scenario(p);
  } catch (const sim::ScenarioError& e) {
    return e.what();
  }
  return "";
}

// The message is one line that starts "FILE:LINE: key 'KEY': " and contains `reason`.
inline void check_names(const std::string& name, const std::string& text, int line, const std::string& key,
                        const std::string& reason) {
  std::string path;
  const std::string msg = error_of(name, text, &path);
  INFO("message: " << msg);
  CHECK(msg.rfind(path + ":" + std::to_string(line) + ": key '" + key + "': ", 0) == 0);
  CHECK(msg.find(reason) != std::string::npos);
  CHECK(msg.find('\n') == std::string::npos);
}

}  // namespace twip::test
