// twip-param: the firmware's parameters over the bus (firmware/protocol/param_frames.hpp):
// list, get, set, save, reset, dump, load. Usage in param_args.cpp. Every command first asks
// the firmware for its table (info) and refuses a firmware whose table is not this tool's.

#include <array>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "firmware/config/param_table.hpp"
#include "firmware/protocol/param_frames.hpp"
#include "platform/linux/can_bus_url.hpp"
#include "platform/linux/cli_main.hpp"
#include "platform/linux/param/param_args.hpp"
#include "platform/linux/param/param_client.hpp"
#include "platform/linux/param/param_text.hpp"
#include "sim_host/scenario/robot_file.hpp"
#include "sim_host/scenario/scenario_error.hpp"

namespace {

using namespace twip;
using namespace twip::platform;
using protocol::ParamOp;
using protocol::ParamReason;
using protocol::ParamResponse;

// A robot file (it has a [robot] table) is read as twip-sim reads one: every required key,
// the gains it does not give derived for its robot, the whole configuration checked; every
// field is then sent. A file without [robot] (a few fields to change) sets what it names.
std::vector<FieldValue> load_values(const std::string& text, const std::string& path) {
  if (text.find("[robot]") == std::string::npos) return read_toml(text, path);
  sim::RobotFile robot;
  try {
    robot = sim::parse_robot_file(text, path);
  } catch (const sim::ScenarioError& e) {
    throw ParamUsageError(e.what());
  }
  std::array<float, config::kParamCount> values{};
  config::to_values(robot.config, values);
  std::vector<FieldValue> out;
  for (std::size_t i = 0; i < values.size(); ++i) out.push_back({static_cast<int>(i), values[i]});
  return out;
}

constexpr int kExitRefused = 4;

// The firmware said no: its reason, as one line.
class Refused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

const config::ParamField& field(const std::string& name) {
  const config::ParamField* f = config::find_field(name);
  if (f == nullptr) throw ParamUsageError("no parameter '" + name + "' (twip-param list names them)");
  return *f;
}

uint16_t index_of(const config::ParamField& f) { return static_cast<uint16_t>(config::field_index(f.name)); }

std::string range_text(const config::ParamField& f) {
  if (f.type == config::FieldType::kChoice) return std::string("{").append(f.choices) + "}";
  if (f.type == config::FieldType::kSign) return "{-1, +1}";
  std::string s = "[";
  s += format_value(f, f.min);
  s += ", ";
  s += format_value(f, f.max);
  s += "]";
  return s;
}

// The firmware's reason, with what it refers to.
std::string why(const ParamResponse& r) {
  std::string s = protocol::to_string(r.reason);
  const auto fields = config::param_fields();
  if (r.reason == ParamReason::kConfigInvalid) {
    if (r.index < fields.size()) s += std::string(" at ") + fields[r.index].name;
    else s += " (a derived part: the LQR closed loop, the robot model or a component's own limit)";
  } else if (r.index < fields.size() && (r.reason == ParamReason::kOutOfRange)) {
    s += " " + range_text(fields[r.index]) + " " + fields[r.index].unit;
  }
  if (r.index < fields.size() && r.reason != ParamReason::kUnknownIndex)
    s += "; it stays " + format_value(fields[r.index], r.value);
  return s;
}

ParamResponse must(const ParamResponse& r, const std::string& what) {
  if (r.reason != ParamReason::kOk) throw Refused(what + ": refused: " + why(r));
  return r;
}

// The firmware's table must be this tool's, row for row.
void check_peer(ParamClient& c) {
  const ParamResponse r = must(c.request(ParamOp::kInfo), "info");
  const auto n = config::param_fields().size();
  if (r.index != n || r.value != static_cast<float>(config::table_schema())) {
    char line[200];
    std::snprintf(line, sizeof line,
                  "the firmware's parameter table (%u fields, schema 0x%04X) is not this tool's (%zu fields, schema "
                  "0x%04X): refusing to read or write it",
                  static_cast<unsigned>(r.index), static_cast<unsigned>(r.value), n,
                  static_cast<unsigned>(config::table_schema()));
    throw Refused(line);
  }
}

std::vector<float> all_values(ParamClient& c) {
  std::vector<float> v;
  for (const config::ParamField& f : config::param_fields())
    v.push_back(must(c.request(ParamOp::kGet, index_of(f)), std::string("get ") + f.name).value);
  return v;
}

int run(const ParamArgs& a) {
  std::unique_ptr<CanBackend> bus = open_can_bus(a.bus);
  ParamClient c(*bus, a.timeout_ms);
  // Bad input is found before anything is sent.
  std::vector<FieldValue> file_values;
  const config::ParamField* f = nullptr;
  float value = 0.0f;
  if (a.command == ParamCommand::kGet || a.command == ParamCommand::kSet) f = &field(a.name);
  if (a.command == ParamCommand::kSet && !parse_value(*f, a.value, value))
    throw ParamUsageError("set " + a.name + ": '" + a.value + "' is not " +
                          (f->type == config::FieldType::kChoice ? "one of " + range_text(*f) : std::string("a number")));
  if (a.command == ParamCommand::kLoad) {
    std::ifstream in(a.file, std::ios::binary);
    if (!in) throw ParamUsageError(a.file + ": cannot read");
    std::ostringstream text;
    text << in.rdbuf();
    file_values = load_values(text.str(), a.file);
  }
  check_peer(c);
  switch (a.command) {
    case ParamCommand::kList: {
      const std::vector<float> v = all_values(c);
      const auto fields = config::param_fields();
      for (size_t i = 0; i < fields.size(); ++i) {
        const config::ParamField& p = fields[i];
        std::printf("%-30s = %-12s %-10s %-24s %s\n", p.name, format_value(p, v[i]).c_str(), p.unit,
                    range_text(p).c_str(), p.meaning);
      }
      break;
    }
    case ParamCommand::kGet:
      std::printf("%s\n", format_value(*f, must(c.request(ParamOp::kGet, index_of(*f)), "get " + a.name).value).c_str());
      break;
    case ParamCommand::kSet: {
      const std::string what = "set " + a.name + " " + a.value;
      const ParamResponse staged = must(c.request(ParamOp::kSet, index_of(*f), value), what);
      must(c.request(ParamOp::kCommit), what);
      const std::string unit = std::string(f->unit) == "-" ? "" : std::string(" ") + f->unit;
      std::printf("twip-param: %s = %s%s (running; save keeps it)\n", f->name,
                  format_value(*f, staged.value).c_str(), unit.c_str());
      break;
    }
    case ParamCommand::kSave:
      must(c.request(ParamOp::kSave), "save");
      std::printf("twip-param: saved\n");
      break;
    case ParamCommand::kReset:
      must(c.request(ParamOp::kReset), "reset");
      std::printf("twip-param: the running parameters are the defaults (save keeps them)\n");
      break;
    case ParamCommand::kDump: {
      const std::vector<float> v = all_values(c);
      std::cout << dump_toml(v, config::table_schema());
      break;
    }
    case ParamCommand::kLoad: {
      for (const FieldValue& fv : file_values) {
        const config::ParamField& p = config::param_fields()[static_cast<size_t>(fv.index)];
        must(c.request(ParamOp::kSet, static_cast<uint16_t>(fv.index), fv.value),
             a.file + ": set " + p.name + " " + format_value(p, fv.value));
      }
      must(c.request(ParamOp::kCommit), a.file + ": commit");
      std::printf("twip-param: %zu parameters from %s running (save keeps them)\n",
                  file_values.size(), a.file.c_str());
      break;
    }
  }
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  return twip::platform::run_cli<ParamUsageError>("twip-param", [&] {
    const ParamArgs a = parse_param_args(std::vector<std::string>(argv + 1, argv + argc));
    if (a.help) {
      std::cout << param_usage();
      return kExitOk;
    }
    try {
      return run(a);
    } catch (const Refused& e) {
      std::cerr << "twip-param: " << e.what() << "\n";
      return kExitRefused;
    } catch (const ParamTimeout& e) {
      std::cerr << "twip-param: " << e.what() << "\n";
      return kExitPeerLost;
    } catch (const ParamFileError& e) {
      std::cerr << "twip-param: " << e.what() << "\n";
      return kExitBadInput;
    }
  });
}
