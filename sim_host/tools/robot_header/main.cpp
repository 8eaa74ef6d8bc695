// twip-robot-header: writes the C++ header a board or PIL image is built with from a robot
// file (robot_header.hpp).
//   twip-robot-header ROBOT.toml --out FILE.hpp [--source NAME]
//   twip-robot-header --table      README.md's parameter table (markdown) on stdout
// exit: 0 written, 2 bad input (one line on stderr).
#include <cstdio>
#include <exception>
#include <fstream>
#include <string>
#include <vector>

#include "sim_host/scenario/scenario_error.hpp"
#include "sim_host/tools/robot_header/robot_header.hpp"

namespace {

constexpr const char* kUsage =
    "usage: twip-robot-header ROBOT.toml --out FILE.hpp [--source NAME]\n"
    "       twip-robot-header --table   (README.md's parameter table, markdown)\n";

int fail(const std::string& why) {
  std::fprintf(stderr, "twip-robot-header: %s\n", twip::sim::one_line(why).c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  std::string robot, out, source;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (a == "--table") {
      if (args.size() != 1) return fail("--table takes no other argument");
      std::fputs(twip::sim::parameter_table_markdown().c_str(), stdout);
      return 0;
    }
    if (a == "--out" || a == "--source") {
      if (i + 1 >= args.size() || args[i + 1].empty()) return fail(a + ": needs a value");
      (a == "--out" ? out : source) = args[++i];
    } else if (!a.empty() && a[0] == '-') {
      return fail("unknown flag '" + a + "' (try --help)");
    } else if (robot.empty() && !a.empty()) {
      robot = a;
    } else {
      return fail("takes one robot file (got '" + a + "' too)");
    }
  }
  if (robot.empty() || out.empty()) return fail("needs a robot file and --out FILE.hpp (try --help)");
  try {
    const twip::sim::RobotFile f = twip::sim::load_robot_file(robot);
    const std::string text = twip::sim::robot_header_text(f, source.empty() ? robot : source);
    std::ofstream file(out, std::ios::binary | std::ios::trunc);
    file << text;
    file.close();
    if (!file) return fail(out + ": cannot write");
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  return 0;
}
