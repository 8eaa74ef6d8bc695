// twip-teleop as a program: the test is the bus (a UDP port the teleop sends to) and, in
// keyboard mode, the person at a pseudo-terminal; in joystick mode a FIFO stands in for
// /dev/input/js0 and the test writes struct js_event into it.

#include <doctest/doctest.h>

#include <fcntl.h>
#include <linux/joystick.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "firmware/protocol/drive_command.hpp"
#include "firmware/protocol/telemetry_frames.hpp"
#include "platform/linux/udp_can_bus.hpp"

using namespace std::chrono_literals;
using twip::protocol::DriveCommand;
using twip::protocol::OperatorRequest;

namespace {

// A spawned twip-teleop; stdin/stdout/stderr on `tty_fd` if given (the pty's slave).
struct Teleop {
  pid_t pid = -1;
  std::optional<int> status;

  Teleop(const std::vector<std::string>& args, int tty_fd, int out_fd) {
    std::vector<std::string> argv{TWIP_TELEOP_BIN};
    argv.insert(argv.end(), args.begin(), args.end());
    pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      setsid();
      if (tty_fd >= 0) {
        dup2(tty_fd, 0);
        dup2(tty_fd, 1);
        dup2(tty_fd, 2);
      } else {
        const int null = open("/dev/null", O_RDONLY);
        dup2(null, 0);
        dup2(out_fd, 1);
        dup2(out_fd, 2);
      }
      std::vector<char*> c;
      for (auto& a : argv) c.push_back(a.data());
      c.push_back(nullptr);
      execv(c[0], c.data());
      _exit(127);
    }
  }
  ~Teleop() {
    if (!status && pid > 0) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
  }
  std::optional<int> wait(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (!status && std::chrono::steady_clock::now() < end) {
      int st = 0;
      if (waitpid(pid, &st, WNOHANG) == pid) {
        status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      } else {
        std::this_thread::sleep_for(5ms);
      }
    }
    return status;
  }
};

struct Received {
  std::vector<DriveCommand> frames;
  int bad = 0;  // frames that do not decode
};

// Takes drive frames from `bus` until `done` holds for what has arrived, or the timeout.
bool collect(twip::platform::UdpCanBus& bus, Received& r, const std::function<bool(const Received&)>& done,
             std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (done(r)) return true;
    twip::hal::CanFrame f;
    if (bus.receive(f, 10000) != twip::hal::CanResult::kOk) continue;
    const auto d = twip::protocol::decode_drive_command(f);
    if (d.ok()) {
      r.frames.push_back(d.value);
    } else {
      ++r.bad;
    }
  }
  return done(r);
}

bool last_is(const Received& r, OperatorRequest req) { return !r.frames.empty() && r.frames.back().request == req; }

std::string bus_flag(const twip::platform::UdpCanBus& bus) {
  return "udp:127.0.0.1:0,peer=127.0.0.1:" + std::to_string(bus.local_port());
}

std::string drain_text(int fd) {
  std::string s;
  char b[4096];
  for (;;) {
    const ssize_t n = read(fd, b, sizeof b);
    if (n <= 0) break;
    s.append(b, static_cast<size_t>(n));
  }
  return s;
}

// The counters of consecutive frames run +1 mod 16 (one sender, no frame lost on loopback).
bool counters_roll(const Received& r) {
  for (size_t i = 1; i < r.frames.size(); ++i) {
    if (r.frames[i].counter != (r.frames[i - 1].counter + 1) % 16) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("keyboard on a pseudo-terminal: arm, arrows, space, e-stop, quit disarms and restores the terminal") {
  twip::platform::UdpCanBus bus({{"127.0.0.1", 0}, std::nullopt});
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  REQUIRE(master >= 0);
  REQUIRE(grantpt(master) == 0);
  REQUIRE(unlockpt(master) == 0);
  const int slave = open(ptsname(master), O_RDWR | O_NOCTTY);
  REQUIRE(slave >= 0);
  termios before{};
  REQUIRE(tcgetattr(slave, &before) == 0);
  REQUIRE((before.c_lflag & ICANON) != 0);
  fcntl(master, F_SETFL, O_NONBLOCK);

  Teleop t({"--bus", bus_flag(bus), "--speed-step", "0.1", "--yaw-step", "0.2"}, slave, -1);
  const auto type = [&](const std::string& keys) {
    REQUIRE(write(master, keys.data(), keys.size()) == static_cast<ssize_t>(keys.size()));
  };
  Received r;
  // GIVEN the teleop running, frames at rest with no request arrive
  REQUIRE(collect(bus, r, [](const Received& x) { return x.frames.size() >= 3; }, 5s));
  // raw mode is on while it runs
  termios during{};
  tcgetattr(slave, &during);
  CHECK((during.c_lflag & (ICANON | ECHO)) == 0);
  CHECK(r.frames.back().request == OperatorRequest::kNone);
  CHECK(r.frames.back().speed_mps == 0.0f);

  // WHEN a is pressed THEN arm is held for 10 frames, then released
  type("a");
  REQUIRE(collect(bus, r, [](const Received& x) { return last_is(x, OperatorRequest::kArm); }, 2s));
  const size_t arm_start = r.frames.size() - 1;
  REQUIRE(collect(bus, r, [&](const Received& x) { return x.frames.size() > arm_start + 10; }, 2s));
  for (size_t i = arm_start; i < arm_start + 10; ++i) CHECK(r.frames[i].request == OperatorRequest::kArm);
  CHECK(r.frames[arm_start + 10].request == OperatorRequest::kNone);

  // WHEN up three times and left once THEN 0.3 m/s and 0.2 rad/s (left positive)
  type("\x1b[A\x1b[A\x1b[A\x1b[D");
  REQUIRE(collect(bus, r, [](const Received& x) {
    return !x.frames.empty() && std::abs(x.frames.back().speed_mps - 0.3f) < 1e-3f &&
           std::abs(x.frames.back().yaw_rate_radps - 0.2f) < 1e-3f;
  }, 2s));
  // AND right twice turns right; down once slows
  type("\x1b[C\x1b[C\x1b[B");
  REQUIRE(collect(bus, r, [](const Received& x) {
    return !x.frames.empty() && std::abs(x.frames.back().speed_mps - 0.2f) < 1e-3f &&
           std::abs(x.frames.back().yaw_rate_radps + 0.2f) < 1e-3f;
  }, 2s));

  // WHEN the firmware's telemetry comes back THEN the status line shows it
  twip::ControlOutput out;
  out.telemetry.mode = twip::Mode::kBalance;
  out.telemetry.theta_b_rad = 0.05f;
  REQUIRE(bus.send(twip::protocol::encode_telemetry_state(out)) == twip::hal::CanResult::kOk);
  std::string screen;
  const auto deadline = std::chrono::steady_clock::now() + 3s;
  while (screen.find("mode balance") == std::string::npos && std::chrono::steady_clock::now() < deadline) {
    screen += drain_text(master);
    std::this_thread::sleep_for(20ms);
  }
  CHECK(screen.find("mode balance") != std::string::npos);
  CHECK(screen.find("tilt +0.050 rad") != std::string::npos);

  // WHEN space THEN both targets go to zero
  type(" ");
  REQUIRE(collect(bus, r, [](const Received& x) {
    return !x.frames.empty() && x.frames.back().speed_mps == 0.0f && x.frames.back().yaw_rate_radps == 0.0f;
  }, 2s));
  // WHEN e THEN e-stop frames
  type("e");
  REQUIRE(collect(bus, r, [](const Received& x) { return last_is(x, OperatorRequest::kEstop); }, 2s));

  // WHEN q THEN disarm frames at rest, the program exits 0 and the terminal is as before
  type("q");
  REQUIRE(collect(bus, r, [](const Received& x) { return last_is(x, OperatorRequest::kDisarm); }, 2s));
  const auto rc = t.wait(5s);
  REQUIRE(rc.has_value());
  CHECK(*rc == 0);
  collect(bus, r, [](const Received&) { return false; }, 100ms);
  size_t disarms = 0;
  for (auto it = r.frames.rbegin(); it != r.frames.rend() && it->request == OperatorRequest::kDisarm; ++it) {
    ++disarms;
    CHECK(it->speed_mps == 0.0f);
    CHECK(it->yaw_rate_radps == 0.0f);
  }
  CHECK(disarms == 10);
  CHECK(r.bad == 0);
  CHECK(counters_roll(r));
  termios after{};
  REQUIRE(tcgetattr(slave, &after) == 0);
  CHECK(after.c_lflag == before.c_lflag);
  CHECK(after.c_iflag == before.c_iflag);
  close(slave);
  close(master);
}

TEST_CASE("SIGTERM in keyboard mode disarms before exit and restores the terminal") {
  twip::platform::UdpCanBus bus({{"127.0.0.1", 0}, std::nullopt});
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  REQUIRE(master >= 0);
  grantpt(master);
  unlockpt(master);
  const int slave = open(ptsname(master), O_RDWR | O_NOCTTY);
  termios before{};
  tcgetattr(slave, &before);
  Teleop t({"--bus", bus_flag(bus)}, slave, -1);
  Received r;
  REQUIRE(collect(bus, r, [](const Received& x) { return x.frames.size() >= 2; }, 5s));
  kill(t.pid, SIGTERM);
  REQUIRE(collect(bus, r, [](const Received& x) { return last_is(x, OperatorRequest::kDisarm); }, 2s));
  REQUIRE(t.wait(5s).has_value());
  CHECK(*t.status == 0);
  termios after{};
  tcgetattr(slave, &after);
  CHECK(after.c_lflag == before.c_lflag);
  close(slave);
  close(master);
}

TEST_CASE("joystick through a FIFO of js_event: sticks to speed and yaw rate, buttons held, EOF disarms") {
  twip::platform::UdpCanBus bus({{"127.0.0.1", 0}, std::nullopt});
  char dir[] = "/tmp/twip_teleop_js_XXXXXX";
  REQUIRE(mkdtemp(dir) != nullptr);
  const std::string fifo = std::string(dir) + "/js0";
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  const int js = open(fifo.c_str(), O_RDWR | O_CLOEXEC);  // a writer from the start: the teleop sees no EOF yet
  REQUIRE(js >= 0);
  const int out = open("/dev/null", O_WRONLY);
  Teleop t({"--bus", bus_flag(bus), "--joystick", fifo, "--max-speed", "1.0", "--max-yaw-rate", "2.0",
            "--dead-zone", "0.1", "--button-estop", "5"},
           -1, out);
  const auto event = [&](uint8_t type, uint8_t number, int16_t value) {
    js_event e{};
    e.type = type;
    e.number = number;
    e.value = value;
    REQUIRE(write(js, &e, sizeof e) == static_cast<ssize_t>(sizeof e));
  };
  Received r;
  // GIVEN the kernel's initial state: sticks centred, nothing pressed
  event(JS_EVENT_AXIS | JS_EVENT_INIT, 0, 0);
  event(JS_EVENT_AXIS | JS_EVENT_INIT, 1, 0);
  event(JS_EVENT_BUTTON | JS_EVENT_INIT, 0, 0);
  REQUIRE(collect(bus, r, [](const Received& x) { return x.frames.size() >= 2; }, 5s));
  CHECK(r.frames.back().speed_mps == 0.0f);
  // WHEN the left stick is pushed fully forward and half way left (past the dead zone)
  event(JS_EVENT_AXIS, 1, -32767);
  event(JS_EVENT_AXIS, 0, static_cast<int16_t>(-32767 * 0.55));
  REQUIRE(collect(bus, r, [](const Received& x) {
    return !x.frames.empty() && std::abs(x.frames.back().speed_mps - 1.0f) < 1e-3f;
  }, 2s));
  CHECK(r.frames.back().yaw_rate_radps == doctest::Approx(1.0f).epsilon(2e-3));  // half of 2 rad/s, turning left
  // WHEN a small stick wobble inside the dead zone THEN zero
  event(JS_EVENT_AXIS, 0, 2000);
  REQUIRE(collect(bus, r, [](const Received& x) { return !x.frames.empty() && x.frames.back().yaw_rate_radps == 0.0f; }, 2s));
  // WHEN the arm button is held THEN arm in every frame until it is released
  event(JS_EVENT_BUTTON, 0, 1);
  REQUIRE(collect(bus, r, [](const Received& x) { return last_is(x, OperatorRequest::kArm); }, 2s));
  std::this_thread::sleep_for(300ms);
  r.frames.clear();
  REQUIRE(collect(bus, r, [](const Received& x) { return x.frames.size() >= 5; }, 2s));
  for (const auto& f : r.frames) CHECK(f.request == OperatorRequest::kArm);  // 0.3 s > a key's 0.2 s: a level
  event(JS_EVENT_BUTTON, 0, 0);
  REQUIRE(collect(bus, r, [](const Received& x) { return last_is(x, OperatorRequest::kNone); }, 2s));
  // WHEN the e-stop button (flag --button-estop 5) THEN e-stop
  event(JS_EVENT_BUTTON, 5, 1);
  REQUIRE(collect(bus, r, [](const Received& x) { return last_is(x, OperatorRequest::kEstop); }, 2s));
  // WHEN the device goes away (EOF) THEN disarm at rest and exit 0
  close(js);
  REQUIRE(collect(bus, r, [](const Received& x) { return last_is(x, OperatorRequest::kDisarm); }, 3s));
  REQUIRE(t.wait(5s).has_value());
  CHECK(*t.status == 0);
  CHECK(r.frames.back().speed_mps == 0.0f);
  CHECK(r.bad == 0);
  close(out);
  unlink(fifo.c_str());
  rmdir(dir);
}

TEST_CASE("--script plays a timeline at 50 Hz: targets, requests, a silent gap, then disarm") {
  twip::platform::UdpCanBus bus({{"127.0.0.1", 0}, std::nullopt});
  char dir[] = "/tmp/twip_teleop_script_XXXXXX";
  REQUIRE(mkdtemp(dir) != nullptr);
  const std::string script = std::string(dir) + "/drive.toml";
  std::ofstream(script) << "[[command]]\ntime = 0\nrequest = \"arm\"\n\n"
                           "[[command]]\ntime = 0.3\nspeed = 0.5\nyaw_rate = -0.4\n\n"
                           "[[command]]\ntime = 0.6\nsilent = true\n\n"
                           "[[command]]\ntime = 1.0\nrequest = \"estop\"\n";
  const int out = open("/dev/null", O_WRONLY);
  Teleop t({"--bus", bus_flag(bus), "--script", script, "--duration", "1.3"}, -1, out);
  Received r;
  std::vector<std::chrono::steady_clock::time_point> at;
  const auto start = std::chrono::steady_clock::now();
  // stamp each frame on arrival
  const auto end = start + 5s;
  while (std::chrono::steady_clock::now() < end) {
    twip::hal::CanFrame f;
    if (bus.receive(f, 10000) != twip::hal::CanResult::kOk) {
      if (t.wait(0ms)) break;
      continue;
    }
    const auto d = twip::protocol::decode_drive_command(f);
    REQUIRE(d.ok());
    r.frames.push_back(d.value);
    at.push_back(std::chrono::steady_clock::now());
  }
  REQUIRE(t.wait(2s).has_value());
  CHECK(*t.status == 0);
  REQUIRE(r.frames.size() > 20);
  // THEN in order: arm frames, the drive frames, a gap of ~0.4 s with nothing, e-stop, disarm x10
  std::vector<OperatorRequest> phases;
  for (const auto& f : r.frames)
    if (phases.empty() || phases.back() != f.request) phases.push_back(f.request);
  CHECK(phases == std::vector<OperatorRequest>{OperatorRequest::kArm, OperatorRequest::kNone, OperatorRequest::kEstop,
                                               OperatorRequest::kDisarm});
  size_t drive = 0;
  double longest_gap_s = 0.0;
  for (size_t i = 0; i < r.frames.size(); ++i) {
    if (r.frames[i].request == OperatorRequest::kNone) {
      ++drive;
      CHECK(r.frames[i].speed_mps == doctest::Approx(0.5f));
      CHECK(r.frames[i].yaw_rate_radps == doctest::Approx(-0.4f));
    }
    if (i > 0) longest_gap_s = std::max(longest_gap_s, std::chrono::duration<double>(at[i] - at[i - 1]).count());
  }
  CHECK(drive >= 10);  // 0.3 s at 50 Hz is 15 frames; a loaded machine may send fewer, never more
  CHECK(drive <= 16);
  CHECK(longest_gap_s > 0.3);  // the silent step: the remote's radio is off
  CHECK(counters_roll(r));
  close(out);
  unlink(script.c_str());
  rmdir(dir);
}

TEST_CASE("bad input: one line on stderr, exit 2") {
  char path[] = "/tmp/twip_teleop_err_XXXXXX";
  const int fd = mkstemp(path);
  REQUIRE(fd >= 0);
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"--max-speed", "9"}, {"--script", "/nonexistent.toml"}, {"--joystick", "/nonexistent/js0"},
           {"--bus", "bogus:1"}, {"--frobnicate"}}) {
    REQUIRE(ftruncate(fd, 0) == 0);
    lseek(fd, 0, SEEK_SET);
    Teleop t(args, -1, fd);
    REQUIRE(t.wait(5s).has_value());
    CHECK(*t.status == 2);
    lseek(fd, 0, SEEK_SET);
    const std::string err = drain_text(fd);
    INFO(err);
    CHECK(err.rfind("twip-teleop: ", 0) == 0);
    CHECK(std::count(err.begin(), err.end(), '\n') == 1);
  }
  close(fd);
  unlink(path);
}
