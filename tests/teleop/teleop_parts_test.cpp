#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "firmware/protocol/telemetry_frames.hpp"
#include "platform/linux/teleop/joystick_state.hpp"
#include "platform/linux/teleop/operator_console.hpp"
#include "platform/linux/teleop/status_line.hpp"
#include "platform/linux/teleop/teleop_args.hpp"
#include "platform/linux/teleop/terminal_keys.hpp"

using namespace twip::platform;
using twip::protocol::OperatorRequest;

namespace {
std::vector<Key> decode(const std::string& bytes) {
  KeyDecoder d;
  std::vector<Key> keys;
  for (char c : bytes) {
    if (const auto k = d.feed(static_cast<uint8_t>(c))) keys.push_back(*k);
  }
  return keys;
}
}  // namespace

TEST_CASE("arrow keys arrive as ESC [ A..D; the letters and space are the remote's buttons") {
  CHECK(decode("\x1b[A\x1b[B\x1b[C\x1b[D") == std::vector<Key>{Key::kUp, Key::kDown, Key::kRight, Key::kLeft});
  CHECK(decode(" adeq") == std::vector<Key>{Key::kSpace, Key::kArm, Key::kDisarm, Key::kEstop, Key::kQuit});
  CHECK(decode("r\x03\x04") == std::vector<Key>{Key::kReset, Key::kQuit, Key::kQuit});
  // an unknown escape sequence and unknown keys give nothing, and do not eat the next key
  CHECK(decode("\x1b[Zx\x1bOa") == std::vector<Key>{Key::kArm});
}

TEST_CASE("a key press holds its request for 10 frames (0.2 s at 50 Hz); a held button wins") {
  OperatorConsole c(1.0, 1.5);
  c.press(OperatorRequest::kArm);
  for (uint32_t i = 0; i < kKeyHoldFrames; ++i) CHECK(c.next_frame().request == OperatorRequest::kArm);
  CHECK(c.next_frame().request == OperatorRequest::kNone);
  c.press(OperatorRequest::kArm);
  c.hold(OperatorRequest::kEstop);
  CHECK(c.next_frame().request == OperatorRequest::kEstop);
  c.hold(OperatorRequest::kNone);
  CHECK(c.next_frame().request == OperatorRequest::kArm);
}

TEST_CASE("targets are clamped to the configured limits; stop zeroes both") {
  OperatorConsole c(1.0, 1.5);
  for (int i = 0; i < 15; ++i) c.nudge(0.1, -0.2);
  CHECK(c.speed_mps() == doctest::Approx(1.0));
  CHECK(c.yaw_rate_radps() == doctest::Approx(-1.5));
  const auto f = c.next_frame();
  CHECK(f.speed_mps == doctest::Approx(1.0f));
  c.stop();
  CHECK(c.next_frame().speed_mps == 0.0f);
  CHECK(c.next_frame().yaw_rate_radps == 0.0f);
}

TEST_CASE("joystick axes read zero inside the dead zone and full at full deflection") {
  JoystickState js;
  const auto event = [&](uint8_t type, uint8_t number, int16_t value) {
    js_event e{};
    e.type = type;
    e.number = number;
    e.value = value;
    js.apply(e);
  };
  event(JS_EVENT_AXIS | JS_EVENT_INIT, 1, 3000);  // 9 % of full: inside a 10 % dead zone
  CHECK(js.axis(1, 0.1) == 0.0);
  event(JS_EVENT_AXIS, 1, -32767);
  CHECK(js.axis(1, 0.1) == doctest::Approx(-1.0));
  event(JS_EVENT_AXIS, 1, static_cast<int16_t>(-32767 * 0.55));  // half way between dead zone and full
  CHECK(js.axis(1, 0.1) == doctest::Approx(-0.5).epsilon(1e-3));
  event(JS_EVENT_AXIS, 0, -32768);
  CHECK(js.axis(0, 0.0) == doctest::Approx(-1.0));
  event(JS_EVENT_BUTTON, 3, 1);
  CHECK(js.button(3));
  event(JS_EVENT_BUTTON, 3, 0);
  CHECK_FALSE(js.button(3));
  CHECK_FALSE(js.button(999));
  CHECK(js.axis(999, 0.1) == 0.0);
}

TEST_CASE("the status line shows the telemetry it has seen, '--' for what it has not") {
  StatusLine s;
  twip::protocol::DriveCommand sending;
  sending.speed_mps = 0.3f;
  sending.request = OperatorRequest::kArm;
  CHECK(s.format(sending).find("mode -- |") != std::string::npos);
  CHECK(s.format(sending).find("sending arm") != std::string::npos);
  twip::ControlOutput out;
  out.telemetry.mode = twip::Mode::kFault;
  out.telemetry.fault = twip::FaultCode::kTilt;
  out.telemetry.theta_b_rad = 0.25f;
  out.telemetry.alpha_hat_rad = -0.1f;
  CHECK(s.accept(twip::protocol::encode_telemetry_state(out)));
  const std::string line = s.format(sending);
  CHECK(line.find("mode fault") != std::string::npos);
  CHECK(line.find("tilt +0.250 rad") != std::string::npos);
  CHECK(line.find("slope -0.100 rad") != std::string::npos);
  CHECK(line.find("last fault 1") != std::string::npos);
  // AND a later healthy frame keeps the last fault on show
  out.telemetry.mode = twip::Mode::kStandby;
  out.telemetry.fault = twip::FaultCode::kNone;
  s.accept(twip::protocol::encode_telemetry_state(out));
  CHECK(s.format(sending).find("last fault 1") != std::string::npos);
  CHECK(s.format(sending).find("yaw rate -- rad/s") != std::string::npos);
  // AND the status frame brings the measured yaw rate and heading
  twip::protocol::TelemetryStatus status;
  status.yaw_rate_radps = 0.5f;
  status.heading_rad = -1.25f;
  CHECK(s.accept(twip::protocol::encode_telemetry_status(status)));
  CHECK(s.format(sending).find("yaw rate +0.500 rad/s") != std::string::npos);
  CHECK(s.format(sending).find("heading -1.250 rad") != std::string::npos);
  CHECK(s.format(sending).find("hold") == std::string::npos);
  // AND the runaway monitor's controlled stop tells the operator to disarm
  status.tracking_hold = true;
  CHECK(s.accept(twip::protocol::encode_telemetry_status(status)));
  CHECK(s.tracking_hold());
  CHECK(s.format(sending).find("(hold: could not follow, disarm)") != std::string::npos);
  CHECK_FALSE(s.accept(twip::hal::CanFrame{}));
}

TEST_CASE("bad flags are one-line usage errors") {
  const auto error = [](std::vector<std::string> args) {
    try {
      parse_teleop_args(args);
    } catch (const TeleopUsageError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(error({"--speed-step"}) == "--speed-step: needs a value");
  CHECK(error({"--max-speed", "2.5"}).find("--max-speed: expected a value in (0, 2") == 0);
  CHECK(error({"--max-yaw-rate", "x"}) == "--max-yaw-rate: 'x' is not a number");
  CHECK(error({"--joystick", "/dev/input/js0", "--script", "s.toml"}) == "--joystick and --script exclude each other");
  CHECK(error({"--duration", "3"}) == "--duration needs --script");
  CHECK(error({"--axis-yaw", "1"}) == "--axis-speed and --axis-yaw must differ");
  CHECK(error({"--button-arm", "300"}) == "--button-arm: expected a whole number 0..255");
  CHECK(error({"--frobnicate"}) == "unknown flag '--frobnicate' (see --help)");
  CHECK(error({"--script", "s.toml", "--duration", "2"}).empty());
}
