// The controller-kind table (firmware/control/controller_kinds.hpp) against every consumer:
// the firmware's Controllers dispatch and FirmwareAppParams, the scenario loader, twip-sim's
// and twip-fw's flag parsers, sweep files, the study's controller list, the PIL image's
// configuration check, the DBC and the README's table. A kind added to the table and missed
// by one of them fails here (and a missed case in Controllers::update fails to compile).
#include <doctest/doctest.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include "firmware/app/firmware_app.hpp"
#include "firmware/control/controllers.hpp"
#include "platform/linux/fw_args.hpp"
#include "platform/qemu-netduinoplus2/pil_config.hpp"
#include "sim_host/cli/cli_args.hpp"
#include "sim_host/cli/study.hpp"
#include "sim_host/pil/pil_config_check.hpp"
#include "sim_host/scenario/scenario_loader.hpp"
#include "sim_host/sweep/sweep_spec.hpp"
#include "tests/scenario/scenario_files.hpp"
#include "tests/sweep/sweep_files.hpp"

using twip::ControllerKind;
using twip::ControllerKindRow;
using twip::kControllerKinds;

namespace {

// Compile-time checks of the lookups (the board uses them in constant expressions too).
static_assert(twip::controller_kind_from_name("lqr-epe") == ControllerKind::kLqrEpe);
static_assert(!twip::controller_kind_from_name("smc-epe-plus").has_value());  // not a table name
static_assert(twip::deprecated_controller_name("smc-epe-plus")->kind == ControllerKind::kLqrEpe);
static_assert(twip::kControllerKindNames == "lqr, smc, smc-epe, lqr-epe");
static_assert(twip::kControllerKindChoices == "lqr|smc|smc-epe|lqr-epe");

std::string joined(const char* separator) {
  std::string out;
  for (const ControllerKindRow& row : kControllerKinds) out += (out.empty() ? "" : separator) + std::string(row.name);
  return out;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test text lacks '" + from + "'");
  return text.replace(at, from.size(), to);
}

twip::sim::Scenario scenario_with(const std::string& kind) {
  return twip::sim::parse_scenario(
      replaced(twip::test::kGoodScenario, "[controller]\nkind = \"none\"", "[controller]\nkind = \"" + kind + "\""),
      "kinds.toml");
}

twip::sim::SweepSpec sweep_with(const std::string& controllers_line) {
  return twip::sim::parse_sweep_spec(replaced(twip::test::kSmallSweep, "controllers = [\"lqr\", \"lqr-epe\"]\n",
                                              controllers_line),
                                     "kinds-sweep.toml");
}

std::optional<twip::sim::ControllerChoice> twip_sim_flag(const std::string& name) {
  return twip::sim::parse_cli({"run", "s.toml", "--controller", name}).run.controller;
}

template <typename Error, typename Parse>
std::string error_of(Parse parse) {
  try {
    parse();
  } catch (const Error& e) {
    return e.what();
  }
  return "accepted";
}

// Each kind's class on its own, on the robot and with the Params Controllers was given.
twip::ControllerOutput alone(ControllerKind kind, const twip::RobotParams& robot, const twip::Controllers::Params& p,
                              const twip::ControllerInput& in) {
  switch (kind) {
    case ControllerKind::kLqr: return twip::Lqr(robot, p.lqr).update(in);
    case ControllerKind::kSmc: return twip::Smc(robot, p.smc).update(in);
    case ControllerKind::kSmcEpe: return twip::SmcEpe(robot, p.smc_epe).update(in);
    case ControllerKind::kLqrEpe: return twip::LqrEpe(robot, p.lqr_epe).update(in);
  }
  throw std::logic_error("a kind of the table with no class in this test");
}

// What this process writes to stderr between construction and text().
class StderrCapture {
 public:
  StderrCapture() : file_(std::tmpfile()), saved_(::dup(2)) {
    if (file_ == nullptr || saved_ < 0) throw std::runtime_error("cannot capture stderr");
    std::fflush(stderr);
    ::dup2(::fileno(file_), 2);
  }
  ~StderrCapture() {
    restore();
    std::fclose(file_);
  }
  std::string text() {
    restore();
    std::rewind(file_);
    std::string out;
    for (int c = std::fgetc(file_); c != EOF; c = std::fgetc(file_)) out += static_cast<char>(c);
    return out;
  }

 private:
  void restore() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    ::dup2(saved_, 2);
    ::close(saved_);
    saved_ = -1;
  }
  std::FILE* file_;
  int saved_;
};

}  // namespace

TEST_CASE("GIVEN the controller-kind table THEN names and kinds are unique, the values are the fixed ones, and the lookups invert each other") {
  std::set<std::string> names;
  std::set<int> values;
  for (const ControllerKindRow& row : kControllerKinds) {
    CAPTURE(row.name);
    names.insert(row.name);
    values.insert(static_cast<int>(row.kind));
    CHECK(std::string(row.what).size() > 10);  // says what it is
    CHECK(twip::controller_kind_from_name(row.name) == row.kind);
    CHECK(std::string(twip::controller_kind_name(row.kind)) == row.name);
    CHECK(twip::is_controller_kind(row.kind));
  }
  CHECK(names.size() == kControllerKinds.size());
  CHECK(values.size() == kControllerKinds.size());
  // the numbers FirmwareAppParams::drive has always held
  CHECK(static_cast<int>(ControllerKind::kLqr) == 0);
  CHECK(static_cast<int>(ControllerKind::kSmc) == 1);
  CHECK(static_cast<int>(ControllerKind::kSmcEpe) == 2);
  CHECK(static_cast<int>(ControllerKind::kLqrEpe) == 3);
  // AND the name lists are the table's names
  CHECK(std::string(twip::kControllerKindNames) == joined(", "));
  CHECK(std::string(twip::kControllerKindChoices) == joined("|"));
  CHECK(twip::sim::controller_choice_names() == "none, " + joined(", "));
  // AND a number outside the table is no kind
  const auto stray = static_cast<ControllerKind>(200);
  CHECK_FALSE(twip::is_controller_kind(stray));
  CHECK(std::string(twip::controller_kind_name(stray)) == "?");
  CHECK_FALSE(twip::controller_kind_from_name("pid").has_value());
  // AND a deprecated name is never a table name
  for (const twip::DeprecatedControllerName& old : twip::kDeprecatedControllerNames) CHECK(names.count(old.name) == 0);
}

TEST_CASE("GIVEN each kind of the table WHEN its name goes through every parser THEN each gives that kind back") {
  for (const ControllerKindRow& row : kControllerKinds) {
    CAPTURE(row.name);
    // scenario file [controller] kind
    const twip::sim::Scenario s = scenario_with(row.name);
    CHECK(s.controller == row.kind);
    CHECK(std::string(twip::sim::controller_name(s.controller)) == row.name);
    // twip-sim run --controller
    const auto sim_flag = twip_sim_flag(row.name);
    REQUIRE(sim_flag.has_value());
    CHECK(*sim_flag == row.kind);
    // twip-fw --controller
    CHECK(twip::platform::parse_fw_args({"--controller", row.name}).controller == row.kind);
    // a sweep file's controllers
    const twip::sim::SweepSpec one = sweep_with("controllers = [\"" + std::string(row.name) + "\"]\n");
    REQUIRE(one.controllers.size() == 1);
    CHECK(one.controllers[0] == row.kind);
  }
  // AND "none" is the simulator's, never the firmware's
  CHECK(scenario_with("none").controller == twip::sim::kNoController);
  CHECK(error_of<twip::platform::FwUsageError>([] { twip::platform::parse_fw_args({"--controller", "none"}); }) ==
        "--controller: 'none' is not a firmware controller (expected " + joined(", ") + ")");
  CHECK(error_of<twip::sim::ScenarioError>([] { sweep_with("controllers = [\"none\"]\n"); }).find("expected one of " + joined(", ")) !=
        std::string::npos);
}

TEST_CASE("GIVEN the study, --controller all and a sweep without controllers THEN each runs every kind of the table, in its order") {
  std::vector<twip::sim::ControllerChoice> table;
  for (const ControllerKindRow& row : kControllerKinds) table.push_back(row.kind);
  CHECK(twip::sim::study_controllers() == table);
  CHECK(twip::sim::default_study(TWIP_SCENARIO_DIR).controllers == table);
  const twip::sim::CliArgs all = twip::sim::parse_cli({"run", "s.toml", "--controller", "all"});
  CHECK(all.run.all_controllers);
  const twip::sim::SweepSpec sweep = sweep_with("");
  CHECK(std::vector<twip::sim::ControllerChoice>(sweep.controllers.begin(), sweep.controllers.end()) == table);
}

TEST_CASE("GIVEN the firmware's Controllers WHEN each kind of the table is asked THEN it answers with that kind's own controller") {
  const twip::RobotParams robot;
  const twip::Controllers::Params params = twip::Controllers::Params::for_robot(robot);
  // a state where every law gives a different torque (leaning, moving, on a slope)
  twip::ControllerInput in;
  in.theta_b_rad = 0.05f;
  in.dtheta_b_radps = 0.1f;
  in.theta_w_rad = 0.3f;
  in.dtheta_w_radps = 1.0f;
  in.pos_ref_m = 0.05f;
  in.vel_ref_mps = 0.3f;
  in.theta_b_eq_rad = 0.02f;
  in.alpha_hat_rad = 0.05f;
  in.wheel_disturbance_nm = 1.0f;
  std::set<float> torques;
  for (const ControllerKindRow& row : kControllerKinds) {
    CAPTURE(row.name);
    twip::Controllers controllers{robot, params};
    const twip::ControllerOutput out = controllers.update(row.kind, in);
    const twip::ControllerOutput own = alone(row.kind, robot, params, in);
    CHECK(out.status == own.status);
    CHECK(out.tau_nm == own.tau_nm);
    CHECK(out.theta_b_ref_rad == own.theta_b_ref_rad);
    CHECK(out.surface == own.surface);
    torques.insert(out.tau_nm);
  }
  CHECK(torques.size() == kControllerKinds.size());  // no two kinds share a law here
  // AND a number outside the table gives zero torque and says so
  twip::Controllers controllers{robot, params};
  const twip::ControllerOutput stray = controllers.update(static_cast<ControllerKind>(200), in);
  CHECK(stray.status == twip::ControllerStatus::kUnknownKind);
  CHECK(stray.tau_nm == 0.0f);
}

TEST_CASE("GIVEN the PIL image's configuration THEN its kind is in the table, every table kind is a valid drive setting, and the host check names kinds from the table") {
  CHECK(twip::is_controller_kind(twip::qemu::kPilController));
  twip::app::FirmwareAppParams app = twip::qemu::pil_app_params();
  REQUIRE(app.validate() == nullptr);
  for (const ControllerKindRow& row : kControllerKinds) {
    CAPTURE(row.name);
    app.drive.controller = row.kind;
    CHECK(app.validate() == nullptr);
    // a scenario the image was built for, but for the controller
    twip::sim::Scenario s = twip::sim::load_scenario(std::string(TWIP_SCENARIO_DIR) + "/paper-piecewise.toml");
    s.controller = row.kind;
    const std::string mismatch = twip::sim::pil_config_mismatch(s);
    if (row.kind == twip::qemu::kPilController) {
      CHECK(mismatch.empty());
    } else {
      CHECK(mismatch == std::string("controller '") + row.name + "' (the image runs " +
                            twip::controller_kind_name(twip::qemu::kPilController) + ")");
    }
  }
  app.drive.controller = static_cast<ControllerKind>(4);
  CHECK(std::string(app.validate()) == "drive");
}

TEST_CASE("GIVEN the DBC THEN no value table lists controller kinds: the kind is configuration (FirmwareAppParams::drive), not on the bus") {
  // When a frame starts carrying the kind, its VAL_ table must be the controller-kind table:
  // this check then turns into that comparison.
  std::ifstream dbc("firmware/protocol/twip.dbc");
  REQUIRE_MESSAGE(dbc.good(), "cannot open firmware/protocol/twip.dbc (run from the repo root)");
  std::string line;
  int tables = 0;
  while (std::getline(dbc, line)) {
    if (line.rfind("VAL_ ", 0) != 0) continue;
    ++tables;
    for (const ControllerKindRow& row : kControllerKinds) {
      std::string label = row.name;  // DBC style: SMC_EPE
      for (char& c : label) c = c == '-' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      CAPTURE(line);
      CHECK(line.find('"' + label + '"') == std::string::npos);
    }
  }
  CHECK(tables > 10);  // the file was read: it has the Mode, Fault, Request, ... tables
}

TEST_CASE("GIVEN README.md's Controller kinds table THEN it lists exactly the table's kinds, values and descriptions, in its order") {
  std::ifstream readme("README.md");
  REQUIRE(readme.good());
  std::string line;
  while (std::getline(readme, line) && line != "### Controller kinds") {
  }
  REQUIRE(line == "### Controller kinds");
  std::vector<std::string> rows;
  while (std::getline(readme, line) && line.rfind("| name |", 0) != 0) {
  }
  REQUIRE(std::getline(readme, line));  // |---|---|---|
  while (std::getline(readme, line) && line.rfind("| `", 0) == 0) rows.push_back(line);
  REQUIRE(rows.size() == kControllerKinds.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ControllerKindRow& row = kControllerKinds[i];
    CAPTURE(rows[i]);
    const std::string prefix = "| `" + std::string(row.name) + "` | ";
    CHECK(rows[i].rfind(prefix, 0) == 0);
    CHECK(rows[i].find(" (" + std::to_string(static_cast<int>(row.kind)) + ") | ") != std::string::npos);
    CHECK(rows[i].ends_with(" | " + std::string(row.what) + " |"));
  }
}

TEST_CASE("GIVEN the deprecated name smc-epe-plus WHEN every parser reads it THEN each gives lqr-epe, the note is on stderr once, and no name list offers it") {
  StderrCapture err;
  // scenario file, twip-sim flag, twip-fw flag, sweep file: twice each
  for (int pass = 0; pass < 2; ++pass) {
    CHECK(scenario_with("smc-epe-plus").controller == ControllerKind::kLqrEpe);
    const auto sim_flag = twip_sim_flag("smc-epe-plus");
    REQUIRE(sim_flag.has_value());
    CHECK(*sim_flag == ControllerKind::kLqrEpe);
    CHECK(twip::platform::parse_fw_args({"--controller", "smc-epe-plus"}).controller == ControllerKind::kLqrEpe);
    const twip::sim::SweepSpec sweep = sweep_with("controllers = [\"lqr\", \"smc-epe-plus\"]\n");
    CHECK(sweep.controllers == std::vector<ControllerKind>{ControllerKind::kLqr, ControllerKind::kLqrEpe});
  }
  CHECK(err.text() == "smc-epe-plus is deprecated: use lqr-epe\n");
  // AND it is no listed name: help texts and the errors for an unknown name
  const std::vector<std::string> texts = {
      twip::platform::fw_usage(),
      twip::sim::usage_text(),
      error_of<twip::platform::FwUsageError>([] { twip::platform::parse_fw_args({"--controller", "pid"}); }),
      error_of<twip::sim::UsageError>([] { twip_sim_flag("pid"); }),
      error_of<twip::sim::ScenarioError>([] { scenario_with("pid"); }),
      error_of<twip::sim::ScenarioError>([] { sweep_with("controllers = [\"pid\"]\n"); }),
  };
  for (const std::string& text : texts) {
    CAPTURE(text);
    CHECK(text.find("lqr-epe") != std::string::npos);
    CHECK(text.find("smc-epe-plus") == std::string::npos);
  }
}
