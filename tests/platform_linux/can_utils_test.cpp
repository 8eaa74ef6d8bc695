// A lockstep candump log (epoch base + simulated time, candump_log.hpp) converted by
// can-utils' log2asc and log2long: every frame comes out once, with its id, length, data and
// simulated time. Without the tools on PATH (Debian: apt-get install can-utils) it prints
// why and exits 77, which ctest reports as skipped.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "platform/linux/candump_log.hpp"

using namespace twip;
using namespace twip::platform;

namespace {

constexpr int kFrames = 2500;        // 2.5 s of ticks: past the 1 s where log2asc's bug shows
constexpr uint64_t kTickUs = 1000;

hal::CanFrame frame_of(int k) {
  hal::CanFrame f;
  switch (k % 4) {
    case 0:  // Get_Encoder_Estimates of node 1: 8 data bytes
      f.id = 0x029;
      f.dlc = 8;
      for (uint8_t i = 0; i < 8; ++i) f.data[i] = static_cast<uint8_t>(k + i);
      break;
    case 1:  // Estop: no data
      f.id = 0x022;
      break;
    case 2:  // a remote request asking for 8 bytes
      f.id = 0x029;
      f.remote = true;
      f.dlc = 8;
      break;
    default:  // an extended frame
      f.id = 0x1ABCDE00u + static_cast<uint32_t>(k % 200);
      f.extended = true;
      f.dlc = 3;
      f.data = {0xDE, 0xAD, static_cast<uint8_t>(k)};
  }
  return f;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string hex_bytes(const hal::CanFrame& f, const char* sep) {
  std::string out;
  char b[4];
  for (uint8_t i = 0; i < f.dlc; ++i) {
    std::snprintf(b, sizeof b, "%02X", f.data[i]);
    if (i > 0) out += sep;
    out += b;
  }
  return out;
}

struct Scratch {
  std::string dir;
  Scratch() {
    char t[] = "/tmp/twip_can_utils_XXXXXX";
    REQUIRE(mkdtemp(t) != nullptr);
    dir = t;
  }
  ~Scratch() { std::system(("rm -rf " + dir).c_str()); }
};

std::string write_lockstep_log(const std::string& dir) {
  const std::string path = dir + "/run.candump";
  const uint64_t base = lockstep_epoch_base_us();
  CandumpWriter w(path, "twip");
  for (int k = 0; k < kFrames; ++k) w.write(base + static_cast<uint64_t>(k) * kTickUs, frame_of(k));
  w.flush();
  return path;
}

}  // namespace

TEST_CASE("GIVEN a lockstep candump log WHEN log2asc converts it THEN one header, and every frame at its simulated time with its id and data") {
  Scratch s;
  const std::string log = write_lockstep_log(s.dir);
  const std::string asc = s.dir + "/run.asc";
  REQUIRE(std::system(("log2asc -I " + log + " -O " + asc + " twip").c_str()) == 0);
  const std::string text = read(asc);
  std::istringstream in(text);
  std::string line;
  int headers = 0, k = 0, mismatched = 0;
  // "   1.250000 1  29              Rx   d 8 00 01 ..." / "... 29  Rx   r 8" / "1ABCDE03x ..."
  const std::regex row(R"(^\s*(\d+)\.(\d{6}) 1\s+([0-9A-F]+)(x?)\s+Rx\s+([dr]) (\d)\s*(.*?)\s*$)");
  while (std::getline(in, line)) {
    if (line.rfind("date ", 0) == 0) ++headers;
    std::smatch m;
    if (!std::regex_match(line, m, row)) continue;
    REQUIRE(k < kFrames);
    const hal::CanFrame f = frame_of(k);
    const uint64_t t_us = std::stoull(m[1].str()) * 1000000u + std::stoull(m[2].str());
    const bool ok = t_us == static_cast<uint64_t>(k) * kTickUs && std::stoul(m[3].str(), nullptr, 16) == f.id &&
                    (m[4].str() == "x") == f.extended && (m[5].str() == "r") == f.remote &&
                    std::stoi(m[6].str()) == f.dlc && m[7].str() == (f.remote ? "" : hex_bytes(f, " "));
    if (!ok) {
      if (mismatched == 0) MESSAGE("first mismatch at frame " << k << ": " << line);
      ++mismatched;
    }
    ++k;
  }
  CHECK(headers == 1);
  CHECK(k == kFrames);
  CHECK(mismatched == 0);
}

TEST_CASE("GIVEN a lockstep candump log WHEN log2long converts it THEN every frame with its id, length and data") {
  Scratch s;
  const std::string log = write_lockstep_log(s.dir);
  const std::string out = s.dir + "/run.long";
  REQUIRE(std::system(("log2long < " + log + " > " + out).c_str()) == 0);
  std::istringstream in(read(out));
  std::string line;
  int k = 0, mismatched = 0;
  // "(1765000000.500000)  twip       029   [8]  00 00 ...   '....'" / "[8]  remote request"
  const std::regex row(R"(^\((\d+)\.(\d{6})\)\s+twip\s+([0-9A-F]+)\s+\[(\d)\]\s*(.*)$)");
  const uint64_t base_s = lockstep_epoch_base_us() / 1000000u;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_match(line, m, row)) continue;
    REQUIRE(k < kFrames);
    const hal::CanFrame f = frame_of(k);
    const uint64_t t_us = (std::stoull(m[1].str()) % 1000u) * 1000000u + std::stoull(m[2].str());
    const std::string rest = m[5].str();
    const std::string data = f.remote ? "remote request" : hex_bytes(f, " ");
    const bool ok = t_us % 1000000u == (static_cast<uint64_t>(k) * kTickUs) % 1000000u &&
                    std::stoull(m[1].str()) <= base_s + 3 && std::stoul(m[3].str(), nullptr, 16) == f.id &&
                    std::stoi(m[4].str()) == f.dlc && rest.rfind(data, 0) == 0;
    if (!ok) {
      if (mismatched == 0) MESSAGE("first mismatch at frame " << k << ": " << line);
      ++mismatched;
    }
    ++k;
  }
  CHECK(k == kFrames);
  CHECK(mismatched == 0);
}

int main(int argc, char** argv) {
  for (const char* tool : {"log2asc", "log2long"}) {
    if (std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) != 0) {
      std::printf("SKIP: can-utils' %s is not on PATH (Debian: apt-get install can-utils)\n", tool);
      return 77;
    }
  }
  doctest::Context context(argc, argv);
  return context.run();
}
