// twip-teleop: the operator's remote on a PC (usage in teleop_args.cpp). One thread: it
// polls its input (terminal, joystick device or the script's clock) and the bus, and sends
// one drive frame every 20 ms on a steady clock.

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "platform/linux/can_bus_url.hpp"
#include "platform/linux/cli_main.hpp"
#include "platform/linux/teleop/joystick_state.hpp"
#include "platform/linux/teleop/operator_console.hpp"
#include "platform/linux/teleop/status_line.hpp"
#include "platform/linux/teleop/teleop_args.hpp"
#include "platform/linux/teleop/terminal_keys.hpp"
#include "sim_host/bus/drive_command_sender.hpp"
#include "sim_host/scenario/operator_timeline.hpp"

namespace {

using namespace twip;
using namespace twip::platform;
using Clock = std::chrono::steady_clock;
using protocol::OperatorRequest;

constexpr auto kFramePeriod = std::chrono::microseconds(static_cast<int64_t>(sim::kDriveCommandPeriod_s * 1e6));
constexpr auto kStatusPeriod = std::chrono::milliseconds(100);
constexpr auto kPipeStatusPeriod = std::chrono::seconds(1);
constexpr int kMaxPollMs = 5;

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

void install_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGHUP, &sa, nullptr);
}

void apply_key(Key k, const TeleopArgs& a, OperatorConsole& c, bool& quit) {
  switch (k) {
    case Key::kUp: c.nudge(a.speed_step_mps, 0.0); break;
    case Key::kDown: c.nudge(-a.speed_step_mps, 0.0); break;
    case Key::kLeft: c.nudge(0.0, a.yaw_step_radps); break;  // yaw rate positive = turning left
    case Key::kRight: c.nudge(0.0, -a.yaw_step_radps); break;
    case Key::kSpace: c.stop(); break;
    case Key::kArm: c.press(OperatorRequest::kArm); break;
    case Key::kDisarm: c.press(OperatorRequest::kDisarm); break;
    case Key::kEstop: c.press(OperatorRequest::kEstop); break;
    case Key::kReset: c.press(OperatorRequest::kReset); break;
    case Key::kQuit: quit = true; break;
  }
}

// The held button of highest precedence: e-stop, disarm, reset, arm.
OperatorRequest joystick_request(const JoystickState& js, const TeleopArgs& a) {
  if (js.button(a.button_estop)) return OperatorRequest::kEstop;
  if (js.button(a.button_disarm)) return OperatorRequest::kDisarm;
  if (js.button(a.button_reset)) return OperatorRequest::kReset;
  if (js.button(a.button_arm)) return OperatorRequest::kArm;
  return OperatorRequest::kNone;
}

class Remote {
 public:
  explicit Remote(hal::CanBus& bus) : bus_(bus) {}
  void send(const protocol::DriveCommand& c) {
    last_ = c;
    if (bus_.send(sender_.next(c)) == hal::CanResult::kOk) {
      ++sent_;
    } else {
      ++failed_;
    }
  }
  const protocol::DriveCommand& last() const { return last_; }
  uint64_t sent() const { return sent_; }
  uint64_t failed() const { return failed_; }

 private:
  hal::CanBus& bus_;
  sim::DriveCommandSender sender_;
  protocol::DriveCommand last_{};
  uint64_t sent_ = 0;
  uint64_t failed_ = 0;
};

int run(const TeleopArgs& a) {
  std::optional<sim::OperatorTimeline> script;
  if (a.input == TeleopInput::kScript) script = sim::load_operator_script(a.script);
  std::optional<sim::ReadyWatcher> scripted;
  if (script) scripted.emplace(*script);
  int input_fd = -1;
  if (a.input == TeleopInput::kJoystick) {
    input_fd = open(a.joystick.c_str(), O_RDONLY | O_NONBLOCK);
    if (input_fd < 0) throw std::invalid_argument(a.joystick + ": cannot open joystick (" + std::strerror(errno) + ")");
  }
  std::unique_ptr<CanBackend> bus = open_can_bus(a.bus);
  std::optional<RawTerminal> terminal;
  if (a.input == TeleopInput::kKeyboard) {
    terminal.emplace(STDIN_FILENO);
    input_fd = STDIN_FILENO;
  }
  install_signals();

  const double duration_s =
      a.duration_s.value_or(script && !script->steps.empty() ? script->steps.back().t_s + 1.0 : 0.0);
  const bool tty_out = isatty(STDOUT_FILENO) != 0;
  OperatorConsole console(a.max_speed_mps, a.max_yaw_rate_radps);
  Remote remote(*bus);
  StatusLine status;
  KeyDecoder keys;
  JoystickState js;
  std::vector<uint8_t> js_bytes;
  const auto start = Clock::now();
  auto next_frame = start;
  auto next_status = start;
  bool quit = false;
  std::string why = "quit";

  while (!quit) {
    if (g_stop) {
      why = "signal";
      break;
    }
    const auto now = Clock::now();
    const double t_s = std::chrono::duration<double>(now - start).count();
    if (script && t_s >= duration_s) {
      why = "end of script";
      break;
    }
    if (now >= next_frame) {
      if (scripted) {
        if (const auto c = scripted->command_at(t_s, status.arm_ready())) remote.send(*c);
      } else {
        if (a.input == TeleopInput::kJoystick) {
          console.set_targets(-js.axis(a.axis_speed, a.dead_zone) * a.max_speed_mps,
                              -js.axis(a.axis_yaw, a.dead_zone) * a.max_yaw_rate_radps);
          console.hold(joystick_request(js, a));
        }
        remote.send(console.next_frame());
      }
      next_frame += kFramePeriod;
      if (next_frame < now) next_frame = now + kFramePeriod;  // fell behind: no burst to catch up
    }
    hal::CanFrame f;
    while (bus->receive(f, 0) == hal::CanResult::kOk) status.accept(f);
    if (now >= next_status) {
      const std::string line = status.format(remote.last());
      if (tty_out) {
        std::printf("\r\x1b[K%s", line.c_str());
      } else {
        std::printf("%s\n", line.c_str());
      }
      std::fflush(stdout);
      next_status = now + (tty_out ? kStatusPeriod : kPipeStatusPeriod);
    }

    const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(next_frame - Clock::now()).count();
    const int timeout_ms = static_cast<int>(std::clamp<int64_t>(wait, 0, kMaxPollMs));
    if (input_fd < 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
      continue;
    }
    pollfd p{input_fd, POLLIN, 0};
    if (poll(&p, 1, timeout_ms) <= 0) continue;
    uint8_t buf[256];
    const ssize_t n = read(input_fd, buf, sizeof buf);
    if (n <= 0) {
      if (n < 0 && (errno == EAGAIN || errno == EINTR)) continue;
      why = a.input == TeleopInput::kJoystick ? "joystick closed" : "end of input";
      break;
    }
    if (a.input == TeleopInput::kKeyboard) {
      for (ssize_t i = 0; i < n && !quit; ++i) {
        if (const auto k = keys.feed(buf[i])) apply_key(*k, a, console, quit);
      }
    } else {
      js_bytes.insert(js_bytes.end(), buf, buf + n);
      size_t used = 0;
      for (; used + sizeof(js_event) <= js_bytes.size(); used += sizeof(js_event)) {
        js_event e{};
        std::memcpy(&e, js_bytes.data() + used, sizeof e);
        js.apply(e);
      }
      js_bytes.erase(js_bytes.begin(), js_bytes.begin() + static_cast<std::ptrdiff_t>(used));
    }
  }

  // Leaving disarms: targets to zero and disarm held for a button press, at the frame rate.
  console.stop();
  for (uint32_t i = 0; i < kKeyHoldFrames; ++i) {
    protocol::DriveCommand c;
    c.request = OperatorRequest::kDisarm;
    remote.send(c);
    std::this_thread::sleep_for(kFramePeriod);
  }
  terminal.reset();
  if (input_fd > STDIN_FILENO) close(input_fd);
  std::printf("%stwip-teleop: %s; sent %llu drive frames (%llu refused by the bus), the last %u of them disarm\n",
              tty_out ? "\r\x1b[K" : "", why.c_str(), static_cast<unsigned long long>(remote.sent()),
              static_cast<unsigned long long>(remote.failed()), kKeyHoldFrames);
  std::fflush(stdout);
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return twip::platform::run_cli<TeleopUsageError>("twip-teleop", [&] {
    const TeleopArgs a = parse_teleop_args(std::vector<std::string>(argv + 1, argv + argc));
    if (a.help) {
      std::cout << teleop_usage();
      return kExitOk;
    }
    return run(a);
  });
}
