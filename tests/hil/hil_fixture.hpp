#pragma once
// Shared set-up of the HIL tests: a scratch directory, a scenario copy with a short
// duration, and the plant + firmware pair on UDP loopback with an ephemeral plant port
// (so tests run in parallel without colliding).

#include <stdlib.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/hil/child_process.hpp"

namespace twip::test {

using namespace std::chrono_literals;

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string scratch_dir(const std::string& tag) {
  std::string t = "/tmp/twip_hil_" + tag + "_XXXXXX";
  if (mkdtemp(t.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  return t;
}

// A copy of sim_host/scenarios/<name>.toml in `dir` (same stem, so twip-sim names its output
// the same) with [run] duration replaced.
inline std::string scenario_copy(const std::string& dir, const std::string& name, double duration_s) {
  std::string text = read_file("sim_host/scenarios/" + name + ".toml");
  const std::regex duration(R"(\nduration = [^\n]*)");
  text = std::regex_replace(text, duration, "\nduration = " + std::to_string(duration_s));
  // A robot file named relative to the scenario's folder, named from the copy's.
  const std::regex robot_file(R"(\nfile = "\.\./\.\./robots/)");
  text = std::regex_replace(text, robot_file, "\nfile = \"" + std::filesystem::absolute("robots").string() + "/");
  const std::string path = dir + "/" + name + ".toml";
  std::ofstream(path) << text;
  return path;
}

inline uint16_t plant_port(const std::string& first_line) {
  std::smatch m;
  if (!std::regex_search(first_line, m, std::regex(R"(port (\d+))"))) return 0;
  return static_cast<uint16_t>(std::stoi(m[1].str()));
}

struct HilPair {
  std::unique_ptr<ChildProcess> plant;
  std::unique_ptr<ChildProcess> fw;
  uint16_t port = 0;
};

// Starts the lockstep plant on an ephemeral port, then the firmware pointed at it.
inline HilPair start_lockstep(const std::string& scenario, const std::vector<std::string>& plant_extra,
                              const std::vector<std::string>& fw_extra) {
  HilPair p;
  std::vector<std::string> pa{TWIP_PLANT_BIN, "--lockstep", "--scenario", scenario, "--bus", "udp:127.0.0.1:0"};
  pa.insert(pa.end(), plant_extra.begin(), plant_extra.end());
  p.plant = std::make_unique<ChildProcess>(pa);
  p.port = plant_port(p.plant->first_line(10s));
  if (p.port == 0) throw std::runtime_error("twip-plant printed no port: " + p.plant->err());
  std::vector<std::string> fa{TWIP_FW_BIN, "--lockstep", "--scenario", scenario, "--bus",
                              "udp:127.0.0.1:0,peer=127.0.0.1:" + std::to_string(p.port)};
  fa.insert(fa.end(), fw_extra.begin(), fw_extra.end());
  p.fw = std::make_unique<ChildProcess>(fa);
  return p;
}

// Run-log rows (header dropped), split into fields.
inline std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::istringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) f.push_back(cell);
    rows.push_back(f);
  }
  return rows;
}

// The run log's mode column (DESIGN.md section 5 layout).
inline constexpr int kModeColumn = 16;

// First run-log row in `mode`, or -1.
inline int first_row_in(const std::vector<std::vector<std::string>>& rows, const std::string& mode) {
  for (size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].size() > kModeColumn && rows[i][kModeColumn] == mode) return static_cast<int>(i);
  }
  return -1;
}

// The ticks twip-plant held the robot before the release, from its summary line, or -1.
inline int held_ticks(const std::string& plant_out) {
  std::smatch m;
  if (!std::regex_search(plant_out, m, std::regex(R"(ticks after (\d+) held)"))) return -1;
  return std::stoi(m[1].str());
}

// One candump -L line: time in us, id, data hex.
struct DumpLine {
  uint64_t time_us = 0;  // simulated time: the line's stamp less the log's epoch base
  uint32_t id = 0;
  std::string data;
};

// A lockstep log is stamped epoch base + simulated time, the base a whole second
// (candump_log.hpp); the first line is at simulated time 0, so the base is its second.
inline std::vector<DumpLine> candump_lines(const std::string& text) {
  std::vector<DumpLine> out;
  std::istringstream in(text);
  std::string line;
  const std::regex re(R"(\((\d+)\.(\d+)\) \S+ ([0-9A-F]+)#(\S*))");
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_match(line, m, re)) continue;
    DumpLine d;
    d.time_us = std::stoull(m[1].str()) * 1000000u + std::stoull(m[2].str());
    d.id = static_cast<uint32_t>(std::stoul(m[3].str(), nullptr, 16));
    d.data = m[4].str();
    out.push_back(d);
  }
  if (!out.empty()) {
    const uint64_t base = out.front().time_us / 1000000u * 1000000u;
    for (DumpLine& d : out) d.time_us -= base;
  }
  return out;
}

// An ODrive Set_Input_Torque payload of +0 or -0 Nm.
inline bool zero_torque(const std::string& hex) { return hex == "0000000000000000" || hex == "0000008000000000"; }

// The last four frames are the firmware's stop: zero torque then IDLE, left (node 1) then
// right (node 2).
inline bool ends_with_zero_torque_and_idle(const std::vector<DumpLine>& lines) {
  if (lines.size() < 4) return false;
  const DumpLine* t = &lines[lines.size() - 4];
  return t[0].id == 0x02E && zero_torque(t[0].data) && t[1].id == 0x027 && t[1].data == "0100000000000000" &&
         t[2].id == 0x04E && zero_torque(t[2].data) && t[3].id == 0x047 && t[3].data == "0100000000000000";
}

// What the drivers were sent from `from_us` on: the torque frames, how many of them were not
// zero, and whether each axis was commanded to IDLE.
struct MotorStop {
  int torque_frames = 0;
  int nonzero_torques = 0;
  bool left_idle = false;
  bool right_idle = false;
};

inline MotorStop motor_stop_after(const std::vector<DumpLine>& lines, uint64_t from_us) {
  MotorStop m;
  for (const DumpLine& d : lines) {
    if (d.time_us < from_us) continue;
    if (d.id == 0x02E || d.id == 0x04E) {
      ++m.torque_frames;
      if (!zero_torque(d.data)) ++m.nonzero_torques;
    }
    if (d.id == 0x027 && d.data == "0100000000000000") m.left_idle = true;
    if (d.id == 0x047 && d.data == "0100000000000000") m.right_idle = true;
  }
  return m;
}

}  // namespace twip::test
