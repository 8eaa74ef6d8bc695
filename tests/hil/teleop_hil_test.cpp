// Lockstep host-in-the-loop driven by twip-teleop --script: twip-plant (time master, paced at
// wall-clock speed, its own timeline off) relays the teleop's UDP link onto the firmware's
// bus; twip-fw runs the FirmwareApp tick with its operator link. The run log shows what the
// operator did.

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "firmware/protocol/drive_command.hpp"
#include "platform/linux/udp_can_bus.hpp"
#include "tests/hil/child_process.hpp"
#include "tests/hil/hil_fixture.hpp"

using namespace twip::test;

namespace {

constexpr size_t kTauApplied = 9, kVelRef = 13, kMode = 16;
constexpr size_t kYawRate = 18, kYawRateRef = 19;  // dpsi_radps, dpsi_ref_radps (steering columns)

// Flat ground, a small lean, LQR; the [[command]] entries make the firmware follow the
// operator (kRemote). The plant does not play them (--no-timeline): the teleop does.
std::string write_scenario(const std::string& dir, const std::string& commands) {
  const std::string path = dir + "/drive.toml";
  std::ofstream(path) << "[terrain]\nkind = \"flat\"\n\n[initial]\nx = 0\ntheta_b = 0.05\n\n"
                         "[reference]\nspeed = 0.0\n\n[controller]\nkind = \"lqr\"\n\n[run]\nduration = 30\nseed = 1\n\n"
                      << commands;
  const std::string script = dir + "/script.toml";
  std::ofstream(script) << commands;
  return path;
}

struct Run {
  std::unique_ptr<ChildProcess> plant, fw, teleop;
  uint16_t operator_port = 0;
};

Run start(const std::string& dir, const std::string& scenario, double plant_duration_s, double teleop_duration_s) {
  Run r;
  r.plant = std::make_unique<ChildProcess>(std::vector<std::string>{
      TWIP_PLANT_BIN, "--lockstep", "--pace", "--no-timeline", "--scenario", scenario, "--bus", "udp:127.0.0.1:0",
      "--operator", "udp:127.0.0.1:0", "--duration", std::to_string(plant_duration_s), "--log", dir + "/plant.csv"});
  const std::string first = r.plant->first_line(10s);
  const uint16_t port = plant_port(first);
  std::smatch m;
  REQUIRE_MESSAGE(std::regex_search(first, m, std::regex(R"(operator port (\d+))")), first);
  r.operator_port = static_cast<uint16_t>(std::stoi(m[1].str()));
  r.fw = std::make_unique<ChildProcess>(std::vector<std::string>{
      TWIP_FW_BIN, "--lockstep", "--scenario", scenario, "--bus", "udp:127.0.0.1:0,peer=127.0.0.1:" + std::to_string(port)});
  r.teleop = std::make_unique<ChildProcess>(std::vector<std::string>{
      TWIP_TELEOP_BIN, "--script", dir + "/script.toml", "--duration", std::to_string(teleop_duration_s), "--bus",
      "udp:127.0.0.1:0,peer=127.0.0.1:" + std::to_string(r.operator_port)});
  return r;
}

void finish(Run& r) {
  const auto t = r.teleop->wait(30s);
  const auto p = r.plant->wait(30s);
  const auto f = r.fw->wait(10s);
  INFO("plant: " << r.plant->out() << r.plant->err());
  INFO("fw: " << r.fw->out() << r.fw->err());
  INFO("teleop: " << r.teleop->out() << r.teleop->err());
  REQUIRE(t.has_value());
  REQUIRE(p.has_value());
  REQUIRE(f.has_value());
  CHECK(*t == 0);
  CHECK(*p == 0);
  CHECK(*f == 0);
}

// "twip-fw: operator link: applied A; rejected: bad checksum B, out of range C, bad format D, repeated counter E, skipped counter F"
std::vector<int> link_counters(const std::string& fw_out) {
  std::smatch m;
  const std::regex re(R"(operator link: applied (\d+); rejected: bad checksum (\d+), out of range (\d+), bad format (\d+), repeated counter (\d+), skipped counter (\d+))");
  if (!std::regex_search(fw_out, m, re)) return {};
  std::vector<int> v;
  for (size_t i = 1; i < m.size(); ++i) v.push_back(std::stoi(m[i].str()));
  return v;
}


}  // namespace

TEST_CASE("GIVEN twip-teleop --script in lockstep WHEN it arms, drives, turns, goes silent, comes back and disarms "
          "THEN the run log shows each transition") {
  const std::string dir = scratch_dir("teleop_drive");
  const std::string scenario = write_scenario(dir,
                                              "[[command]]\ntime = 0\n\n"
                                              "[[command]]\ntime = 0.5\nrequest = \"arm\"\nwhen_ready = true\n\n"
                                              "[[command]]\ntime = 3.0\nspeed = 0.3\n\n"
                                              "[[command]]\ntime = 4.0\nspeed = 0.3\nyaw_rate = 0.5\n\n"
                                              "[[command]]\ntime = 4.5\nsilent = true\n\n"
                                              "[[command]]\ntime = 5.5\nspeed = 0.2\n\n"
                                              "[[command]]\ntime = 6.5\nrequest = \"disarm\"\n");
  Run r = start(dir, scenario, 7.0, 7.5);
  finish(r);
  const auto rows = csv_rows(read_file(dir + "/plant.csv"));
  REQUIRE(rows.size() > 1000);
  // THEN no release before the operator saw the ready light and pressed: the plant held the
  // robot (torque off) through the IMU calibration's two 1 s windows from the first tick
  CHECK(held_ticks(r.plant->out()) >= 2000);
  CHECK(rows.front()[kMode] == "balance");
  // AND the reference follows the operator's 0.3 m/s, never more
  double max_ref = 0.0;
  size_t at_max = 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    const double v = std::stod(rows[i][kVelRef]);
    if (v > max_ref) {
      max_ref = v;
      at_max = i;
    }
  }
  CHECK(max_ref == doctest::Approx(0.3).epsilon(0.01));
  // AND the turn: the yaw-rate reference follows the operator's 0.5 rad/s, never more, and the
  // robot's true yaw rate follows it
  double max_yaw_ref = 0.0, max_yaw = 0.0;
  for (const auto& row : rows) {
    max_yaw_ref = std::max(max_yaw_ref, std::stod(row[kYawRateRef]));
    max_yaw = std::max(max_yaw, std::stod(row[kYawRate]));
  }
  CHECK(max_yaw_ref == doctest::Approx(0.5).epsilon(0.01));
  CHECK(max_yaw > 0.45);
  CHECK(std::stod(rows.front()[kYawRateRef]) == 0.0);
  // AND the silent link (command loss) ramps it to zero while the robot keeps balancing
  size_t lost = at_max;
  while (lost < rows.size() && !(std::stod(rows[lost][kVelRef]) < 1e-3 && rows[lost][kMode] == "balance")) ++lost;
  REQUIRE(lost < rows.size());
  // AND the link back at 0.2 m/s drives again, then the disarm ramps to rest and holds
  size_t back = lost;
  while (back < rows.size() && std::stod(rows[back][kVelRef]) < 0.19) ++back;
  REQUIRE(back < rows.size());
  CHECK(rows[back][kMode] == "balance");
  size_t standby = back;
  while (standby < rows.size() && rows[standby][kMode] != "standby") ++standby;
  REQUIRE(standby < rows.size());
  CHECK(std::stod(rows[standby - 1][kVelRef]) == 0.0);  // at rest before the torque goes off
  for (size_t i = standby; i < rows.size() && rows[i][kMode] == "standby"; ++i) CHECK(std::stod(rows[i][kTauApplied]) == 0.0);
  // AND every frame of the teleop was applied (its counter rolls; the gap restarts the link)
  const auto link = link_counters(r.fw->out());
  REQUIRE(link.size() == 6);
  CHECK(link[0] > 150);
  CHECK(link[1] + link[2] + link[3] + link[4] + link[5] == 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("GIVEN twip-teleop --script in lockstep WHEN bad drive frames arrive and then e-stop THEN the bad frames "
          "are counted and not applied, and the e-stop tick's torque is zero") {
  const std::string dir = scratch_dir("teleop_estop");
  const std::string scenario = write_scenario(dir,
                                              "[[command]]\ntime = 0\n\n"
                                              "[[command]]\ntime = 0.5\nrequest = \"arm\"\nwhen_ready = true\n\n"
                                              "[[command]]\ntime = 3.0\nspeed = 0.3\n\n"
                                              "[[command]]\ntime = 4.5\nrequest = \"estop\"\n");
  Run r = start(dir, scenario, 5.5, 5.0);
  // WHEN, while driving, frames with a bad checksum and an out-of-range speed arrive on the link
  std::this_thread::sleep_for(3300ms);
  twip::platform::UdpCanParams intruder_params;
  intruder_params.local = twip::platform::UdpEndpoint{"127.0.0.1", 0};
  intruder_params.peer = twip::platform::UdpEndpoint{"127.0.0.1", r.operator_port};
  twip::platform::UdpCanBus intruder(intruder_params);
  for (int i = 0; i < 20; ++i) {
    twip::hal::CanFrame bad = twip::protocol::encode_drive_command({1.5f, 0.0f, twip::protocol::OperatorRequest::kNone,
                                                                     static_cast<uint8_t>(i % 16)});
    bad.data[7] ^= 0x01;
    intruder.send(bad);
    intruder.send(twip::protocol::encode_drive_command({2.5f, 0.0f, twip::protocol::OperatorRequest::kNone,
                                                        static_cast<uint8_t>(i % 16)}));
    std::this_thread::sleep_for(10ms);
  }
  finish(r);
  const auto link = link_counters(r.fw->out());
  REQUIRE(link.size() == 6);
  CHECK(link[1] == 20);  // bad checksum
  CHECK(link[2] == 20);  // out of range
  const auto rows = csv_rows(read_file(dir + "/plant.csv"));
  REQUIRE(rows.size() > 500);
  // THEN the reference never saw 1.5 m/s: only the operator's 0.3
  double max_ref = 0.0;
  for (const auto& row : rows) max_ref = std::max(max_ref, std::stod(row[kVelRef]));
  CHECK(max_ref == doctest::Approx(0.3).epsilon(0.01));
  // AND the first FAULT tick (the e-stop frame arrived before its SYNC) holds zero torque, as does every later one
  size_t fault = 0;
  while (fault < rows.size() && rows[fault][kMode] != "fault") ++fault;
  REQUIRE(fault < rows.size());
  REQUIRE(fault > 0);
  CHECK(rows[fault - 1][kMode] == "balance");
  CHECK(std::stod(rows[fault - 1][kTauApplied]) != 0.0);
  for (size_t i = fault; i < rows.size(); ++i) CHECK(std::stod(rows[i][kTauApplied]) == 0.0);
  std::filesystem::remove_all(dir);
}
