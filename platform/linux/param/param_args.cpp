#include "platform/linux/param/param_args.hpp"

#include "platform/linux/flag_number.hpp"

namespace twip::platform {

const char* param_usage() {
  return "usage: twip-param [--bus URL] [--timeout-ms MS] COMMAND\n"
         "  list              every parameter: name, value, unit, range, meaning\n"
         "  get NAME          one value (a choice by name)\n"
         "  set NAME VALUE    check, stage and commit one value (a choice by name or number); save keeps it\n"
         "  save              write the running parameters to the firmware's store (STANDBY only)\n"
         "  reset             the running parameters become the firmware's defaults (save keeps them)\n"
         "  dump              every parameter as a robot-file TOML on stdout (dump > robot.toml)\n"
         "  load FILE         set every parameter FILE gives, then commit them as one (save keeps them)\n"
         "  --bus             socketcan:IFNAME | udp:HOST:PORT[,peer=HOST:PORT] | slcan:DEVICE\n"
         "                    (default udp:127.0.0.1:0,peer=127.0.0.1:11899, twip-plant's --operator port)\n"
         "a committed change runs at once (the loop starts over); set, save, reset and load only in STANDBY\n"
         "exit: 0 done, 2 bad input, 3 no answer, 4 refused by the firmware (its reason on stderr)\n";
}

ParamArgs parse_param_args(const std::vector<std::string>& args) {
  ParamArgs a;
  std::vector<std::string> words;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& f = args[i];
    const auto value = [&]() -> const std::string& { return flag_value<ParamUsageError>(args, i); };
    if (f == "--help" || f == "-h") {
      a.help = true;
    } else if (f == "--bus") {
      a.bus = value();
    } else if (f == "--timeout-ms") {
      a.timeout_ms = flag_whole<ParamUsageError>(f, value(), 1, 600000);
    } else if (f.size() > 1 && f[0] == '-' && f.find_first_not_of("-+.0123456789eE") != std::string::npos) {
      throw ParamUsageError("unknown flag '" + f + "' (try --help)");
    } else {
      words.push_back(f);
    }
  }
  if (a.help) return a;
  if (words.empty()) throw ParamUsageError("needs a command: list, get, set, save, reset, dump or load (try --help)");
  const std::string& c = words[0];
  const auto want = [&](size_t n, const char* what) {
    if (words.size() != n + 1) throw ParamUsageError(c + ": needs " + what);
  };
  if (c == "list") {
    want(0, "no arguments");
    a.command = ParamCommand::kList;
  } else if (c == "get") {
    want(1, "NAME");
    a.command = ParamCommand::kGet;
    a.name = words[1];
  } else if (c == "set") {
    want(2, "NAME VALUE");
    a.command = ParamCommand::kSet;
    a.name = words[1];
    a.value = words[2];
  } else if (c == "save") {
    want(0, "no arguments");
    a.command = ParamCommand::kSave;
  } else if (c == "reset") {
    want(0, "no arguments");
    a.command = ParamCommand::kReset;
  } else if (c == "dump") {
    want(0, "no arguments (dump > robot.toml)");
    a.command = ParamCommand::kDump;
  } else if (c == "load") {
    want(1, "FILE");
    if (words[1].empty()) throw ParamUsageError("load: needs a file name, got an empty one");
    a.command = ParamCommand::kLoad;
    a.file = words[1];
  } else {
    throw ParamUsageError("unknown command '" + c + "': list, get, set, save, reset, dump or load");
  }
  return a;
}

}  // namespace twip::platform
