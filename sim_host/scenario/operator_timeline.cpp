#include "sim_host/scenario/operator_timeline.hpp"

#include <cmath>

#include "sim_host/scenario/scenario_error.hpp"
#include "sim_host/scenario/toml_fields.hpp"

namespace twip::sim {

namespace {

constexpr protocol::OperatorRequest kRequests[] = {
    protocol::OperatorRequest::kNone, protocol::OperatorRequest::kArm, protocol::OperatorRequest::kDisarm,
    protocol::OperatorRequest::kEstop, protocol::OperatorRequest::kReset};

OperatorStep read_step(TomlFields& f) {
  OperatorStep s;
  s.t_s = f.number("time", Bound::kNonNegative);
  s.speed_mps = f.optional_number("speed", Bound::kFinite).value_or(0.0);
  if (std::fabs(s.speed_mps) > protocol::kMaxDriveSpeedMps) f.fail("speed", "must be within +-2 m/s (the drive frame's range)");
  s.yaw_rate_radps = f.optional_number("yaw_rate", Bound::kFinite).value_or(0.0);
  if (std::fabs(s.yaw_rate_radps) > protocol::kMaxDriveYawRateRadps)
    f.fail("yaw_rate", "must be within +-3 rad/s (the drive frame's range)");
  if (const auto name = f.optional_string("request")) {
    if (!operator_request_from_name(*name, s.request))
      f.fail("request", "unknown request '" + *name + "' (expected none, arm, disarm, estop or reset)");
  }
  s.silent = f.optional_bool("silent").value_or(false);
  s.when_ready = f.optional_bool("when_ready").value_or(false);
  if (s.when_ready && s.request != protocol::OperatorRequest::kArm)
    f.fail("when_ready", "applies to request = \"arm\" only (an operator waits for the ready light to arm)");
  if (s.when_ready && s.silent) f.fail("when_ready", "a silent entry sends nothing, so it cannot wait to press");
  f.reject_unknown("time, speed, yaw_rate, request, silent, when_ready");
  return s;
}

}  // namespace

OperatorTimeline OperatorTimeline::arm_at_start() {
  OperatorTimeline t;
  OperatorStep arm;
  arm.request = protocol::OperatorRequest::kArm;
  arm.when_ready = true;
  t.steps.push_back(arm);
  return t;
}

const OperatorStep* OperatorTimeline::at(double t_s) const {
  const OperatorStep* held = nullptr;
  for (const OperatorStep& s : steps) {
    if (s.t_s > t_s) break;
    held = &s;
  }
  return held;
}

std::optional<protocol::DriveCommand> ReadyWatcher::command_at(double t_s, bool arm_ready) {
  const OperatorStep* step = timeline_.at(t_s);
  if (step == nullptr) return std::nullopt;
  if (step->when_ready && arm_ready) ready_step_ = step;
  if (step->silent) return std::nullopt;
  protocol::DriveCommand c;
  c.speed_mps = static_cast<float>(step->speed_mps);
  c.yaw_rate_radps = static_cast<float>(step->yaw_rate_radps);
  c.request = (!step->when_ready || ready_step_ == step) ? step->request : protocol::OperatorRequest::kNone;
  return c;
}

bool operator_request_from_name(const std::string& name, protocol::OperatorRequest& request) {
  for (const protocol::OperatorRequest r : kRequests) {
    if (name == protocol::to_string(r)) {
      request = r;
      return true;
    }
  }
  return false;
}

OperatorTimeline read_operator_timeline(TomlFields& root) {
  const toml::array* entries = root.optional_array("command");
  if (entries == nullptr) return OperatorTimeline::arm_at_start();
  OperatorTimeline t;
  for (size_t i = 0; i < entries->size(); ++i) {
    const std::string path = "command[" + std::to_string(i) + "]";
    const toml::node& n = *entries->get(i);
    const toml::table* table = n.as_table();
    if (table == nullptr) fail_at(root.file(), &n, path, "expected a table ([[command]] entries)");
    TomlFields f(root.file(), path, *table);
    const OperatorStep s = read_step(f);
    if (!t.steps.empty() && !(s.t_s > t.steps.back().t_s))
      f.fail("time", "must be later than the previous entry's (" + std::to_string(t.steps.back().t_s) + " s)");
    t.steps.push_back(s);
  }
  if (t.steps.empty()) root.fail("command", "must hold at least one entry (or leave it out: the operator arms at t = 0)");
  return t;
}

OperatorTimeline load_operator_script(const std::string& path) {
  const toml::table doc = parse_toml(read_input_file(path, "script"), path);
  TomlFields root(path, "", doc);
  if (root.node("command") == nullptr) throw ScenarioError(path + ":1: key 'command': missing (a script is [[command]] entries)");
  OperatorTimeline t = read_operator_timeline(root);
  root.reject_unknown("command");
  return t;
}

}  // namespace twip::sim
