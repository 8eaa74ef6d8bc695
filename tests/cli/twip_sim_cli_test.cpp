#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include "firmware/control/controller_kinds.hpp"
#include "sim_host/report/run_log.hpp"
#include "tests/support/test_files.hpp"

namespace fs = std::filesystem;

namespace {

fs::path scratch() { return twip::test::scratch("twip_cli_test"); }
using twip::test::slurp;

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

struct Outcome {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs twip-sim with `args` (shell words, already quoted where needed).
Outcome twip_sim(const std::string& args) {
  const fs::path out = scratch() / "stdout.txt", err = scratch() / "stderr.txt";
  const std::string cmd = std::string("'") + TWIP_SIM_EXE + "' " + args + " >'" + out.string() + "' 2>'" +
                          err.string() + "'";
  const int status = std::system(cmd.c_str());
  Outcome o;
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.out = slurp(out);
  o.err = slurp(err);
  return o;
}

bool one_line(const std::string& s) { return !s.empty() && s.find('\n') == s.size() - 1; }

const char* kFlatScenario = R"([terrain]
kind = "flat"
[initial]
x = 0
theta_b = 0.0
[reference]
speed = 0.3
[controller]
kind = "none"
[run]
duration = 2.0
seed = 9
)";

}  // namespace

TEST_CASE("bad input exits 2 with one line on stderr naming what is wrong") {
  const fs::path dir = scratch();
  write(dir / "malformed.toml", "[terrain\nkind = \"flat\"\n");
  write(dir / "unknown.toml", std::string(kFlatScenario) + "colour = \"red\"\n");
  std::string fast = kFlatScenario;
  write(dir / "fast.toml", fast.replace(fast.find("speed = 0.3"), 11, "speed = 1.5"));
  struct Case {
    std::string args;
    std::string names;
  };
  const std::string sc = std::string(TWIP_SCENARIO_DIR) + "/paper-sine.toml";
  for (const Case& c : {
           Case{"run '" + (dir / "missing.toml").string() + "'", "missing.toml"},
           Case{"run '" + (dir / "malformed.toml").string() + "'", "malformed.toml:1: malformed TOML"},
           Case{"run '" + (dir / "unknown.toml").string() + "'", "key 'run.colour': unknown key"},
           Case{"run '" + sc + "' --bogus", "unknown option '--bogus'"},
           Case{"--bogus", "unknown option '--bogus'"},
           Case{"frobnicate", "unknown command 'frobnicate'"},
           Case{"run", "needs a scenario file"},
           Case{"run '" + sc + "' --controller pid", "unknown controller 'pid'"},
           Case{"run '" + sc + "' --out", "'--out' needs a value"},
           Case{"run '" + sc + "' --seed -3", "'--seed' needs a"},
           Case{"run '" + sc + "' --torque-limit 0", "'--torque-limit' needs a number"},
           Case{"run '" + sc + "' --torque-limit abc", "'--torque-limit' needs a number"},
           Case{"--torque-limit inf", "'--torque-limit' needs a number"},
           Case{"--duration -1", "'--duration' needs a"},
           Case{"--controller lqr", "unknown option '--controller'"},
           Case{"--out", "'--out' needs a value"},
           Case{"demo now", "'demo' takes no arguments"},
           Case{"run '" + sc + "' '" + sc + "'", "takes one scenario file"},
           // a run shorter than one tick ran zero ticks and reported zero errors
           Case{"run '" + sc + "' --duration 0.0001", "run.duration = 0.0001: must be within [0.001"},
           // a planar budget of 1 mN m is a units mistake, not a motor
           Case{"run '" + sc + "' --torque-limit 0.001", "motor.torque_limit = 0.0005"},
           Case{"run '" + (dir / "fast.toml").string() + "'", "beyond the firmware's limit of 1"},
           // an argument holding a newline cannot split the error line
           Case{"'frob\nnicate'", "unknown command 'frob nicate'"},
           Case{"run ''", "got an empty argument"},
       }) {
    // WHEN twip-sim is called with the bad input
    const Outcome o = twip_sim(c.args);
    INFO("args: " << c.args << "\nstderr: " << o.err);
    // THEN it exits 2, prints nothing on stdout and one line on stderr that names the problem
    CHECK(o.exit_code == 2);
    CHECK(o.out.empty());
    CHECK(one_line(o.err));
    CHECK(o.err.find(c.names) != std::string::npos);
  }
}

TEST_CASE("a run that ends inside the start window says so: a warning, window_s 0 and null errors") {
  // GIVEN a 1.5 s run: the 2 s start window holds all of it
  const fs::path dir = scratch();
  write(dir / "short.toml", kFlatScenario);
  const Outcome o = twip_sim("run '" + (dir / "short.toml").string() + "' --duration 1.5 --no-plots --out '" +
                             (dir / "short-out").string() + "'");
  INFO(o.err);
  REQUIRE(o.exit_code == 0);
  // THEN stderr warns, and summary.json writes no zero errors
  CHECK(o.err.find("warning: short/none: the run (1.5 s) ended inside the 2 s start window") != std::string::npos);
  const std::string json = slurp(dir / "short-out" / "summary.json");
  CHECK(json.find("\"rms_pos_err_m\": null") != std::string::npos);
  CHECK(json.find("\"window_s\": 0,") != std::string::npos);
  CHECK(json.find("\"duration_s\": 1.5") != std::string::npos);
  // AND a run past the window measures it and does not warn
  const Outcome longer = twip_sim("run '" + (dir / "short.toml").string() + "' --duration 3 --no-plots --out '" +
                                  (dir / "long-out").string() + "'");
  REQUIRE(longer.exit_code == 0);
  CHECK(longer.err.find("warning") == std::string::npos);
  CHECK(slurp(dir / "long-out" / "summary.json").find("\"window_s\": 1") != std::string::npos);
}

TEST_CASE("--help prints the usage and exits 0") {
  const Outcome o = twip_sim("--help");
  CHECK(o.exit_code == 0);
  CHECK(o.out.find("twip-sim run FILE.toml") != std::string::npos);
  CHECK(o.err.empty());
}

TEST_CASE("run writes one CSV row per tick under OUT/<scenario>/<controller>.csv") {
  // GIVEN a 2 s zero-torque run on flat ground from exactly upright at rest (an equilibrium)
  const fs::path dir = scratch();
  write(dir / "flat-still.toml", kFlatScenario);
  // WHEN it is run
  const Outcome o =
      twip_sim("run '" + (dir / "flat-still.toml").string() + "' --no-plots --out '" + (dir / "out").string() + "'");
  INFO(o.err);
  REQUIRE(o.exit_code == 0);
  // THEN the log has the exact header and 2000 rows, t from 0 to 1.999 s, in open-loop mode
  std::istringstream csv(slurp(dir / "out" / "flat-still" / "none.csv"));
  std::string line, first, last;
  std::getline(csv, line);
  CHECK(line == twip::sim::kRunLogHeader);
  int rows = 0;
  while (std::getline(csv, line)) {
    if (rows == 0) first = line;
    last = line;
    ++rows;
  }
  CHECK(rows == 2000);
  CHECK(first.rfind("0,", 0) == 0);
  CHECK(last.rfind("1.999,", 0) == 0);
  // (open-loop mode, then the 7 steering columns: no turn, no torque, then the failure verdict)
  CHECK(last.ends_with(",open-loop,0,0,0,0,0,0,0,none"));
  // AND stdout has the run's row of the comparison table and says where it wrote
  CHECK(o.out.find("flat-still       none") != std::string::npos);
  CHECK(o.out.find("summary.json") != std::string::npos);
  CHECK(fs::exists(dir / "out" / "summary.json"));
  CHECK(fs::exists(dir / "out" / "report.md"));
}

TEST_CASE("the same run twice gives byte-identical logs; another seed changes nothing of the plant") {
  const fs::path dir = scratch();
  const std::string sc = std::string(TWIP_SCENARIO_DIR) + "/paper-piecewise.toml";
  // WHEN the shipped piecewise scenario is run twice with the zero-torque controller
  const Outcome a = twip_sim("run '" + sc + "' --controller none --no-plots --out '" + (dir / "a").string() + "'");
  const Outcome b = twip_sim("run '" + sc + "' --controller none --no-plots --out '" + (dir / "b").string() + "'");
  REQUIRE(a.exit_code == 0);
  REQUIRE(b.exit_code == 0);
  const std::string la = slurp(dir / "a" / "paper-piecewise" / "none.csv");
  const std::string lb = slurp(dir / "b" / "paper-piecewise" / "none.csv");
  // THEN the logs are identical bytes (and not empty)
  CHECK(la.size() > 1000);
  CHECK(la == lb);
  // AND with zero torque the sensors' seed cannot move the plant: --seed leaves the log as is
  const Outcome c = twip_sim("run '" + sc + "' --controller none --seed 77 --no-plots --out '" + (dir / "c").string() + "'");
  REQUIRE(c.exit_code == 0);
  CHECK(slurp(dir / "c" / "paper-piecewise" / "none.csv") == la);
}

TEST_CASE("twip-sim demo prints the plant demo table") {
  const Outcome o = twip_sim("demo");
  CHECK(o.exit_code == 0);
  CHECK(o.out.find("paper-sine") != std::string::npos);
  CHECK(o.out.find("paper-piecewise") != std::string::npos);
  CHECK(o.err.empty());
}

TEST_CASE("twip-sim with only --out runs the default study: table, logs, summary, report and plots") {
  const fs::path out = scratch() / "study";
  // WHEN the default study runs (stderr is not a terminal here: no progress line)
  const Outcome o = twip_sim("--out '" + out.string() + "'");
  INFO(o.err);
  REQUIRE(o.exit_code == 0);
  CHECK(o.err.empty());
  // THEN the table has all twelve runs and every output is there
  for (const char* sc : {"paper-sine", "paper-piecewise", "slope-updown"})
    for (const char* c : {"lqr", "smc", "smc-epe", "lqr-epe"}) {
      INFO(sc << "/" << c);
      CHECK(o.out.find(std::string(sc) + std::string(17 - std::string(sc).size(), ' ') + c) != std::string::npos);
      CHECK(fs::exists(out / sc / (std::string(c) + ".csv")));
    }
  CHECK(fs::exists(out / "summary.json"));
  const std::string report = slurp(out / "report.md");
  CHECK(report.find("| paper-sine | lqr-epe |") != std::string::npos);
  CHECK(report.find("## Reading") != std::string::npos);
  // AND the plots exist when Debian's python has matplotlib; otherwise stdout says how to get them
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") == 0) {
    for (const char* png : {"position.png", "velocity.png", "torque.png", "terrain.png", "slope.png"})
      CHECK(fs::exists(out / "paper-sine" / png));
    CHECK(report.find("![paper-sine position](paper-sine/position.png)") != std::string::npos);
  } else {
    CHECK(o.out.find("apt-get install python3-matplotlib") != std::string::npos);
  }
}

TEST_CASE("run --controller all runs every kind of the controller table on one scenario file") {
  const fs::path out = scratch() / "all";
  const std::string sc = std::string(TWIP_SCENARIO_DIR) + "/slope-updown.toml";
  const Outcome o = twip_sim("run '" + sc + "' --controller all --duration 4 --no-plots --out '" + out.string() + "'");
  REQUIRE(o.exit_code == 0);
  for (const twip::ControllerKindRow& row : twip::kControllerKinds)
    CHECK(fs::exists(out / "slope-updown" / (std::string(row.name) + ".csv")));
  // AND --duration shortened every log to 4000 rows plus the header
  std::istringstream csv(slurp(out / "slope-updown" / "lqr.csv"));
  int lines = 0;
  for (std::string l; std::getline(csv, l);) ++lines;
  CHECK(lines == 4001);
}

TEST_CASE("GIVEN the deprecated name smc-epe-plus in the file and on the command line WHEN run THEN it runs lqr-epe and says so once on stderr") {
  const fs::path dir = scratch();
  std::string text = kFlatScenario;
  text.replace(text.find("kind = \"none\""), 13, "kind = \"smc-epe-plus\"");
  text.replace(text.find("duration = 2.0"), 14, "duration = 4.0");
  write(dir / "flat-old-name.toml", text);
  const Outcome o = twip_sim("run '" + (dir / "flat-old-name.toml").string() + "' --controller smc-epe-plus --no-plots --out '" +
                             (dir / "old-name").string() + "'");
  REQUIRE(o.exit_code == 0);
  CHECK(o.err == "smc-epe-plus is deprecated: use lqr-epe\n");
  CHECK(fs::exists(dir / "old-name" / "flat-old-name" / "lqr-epe.csv"));
  CHECK_FALSE(fs::exists(dir / "old-name" / "flat-old-name" / "smc-epe-plus.csv"));
  CHECK(o.out.find("flat-old-name    lqr-epe") != std::string::npos);
}

TEST_CASE("twip-sim sweep: a small sweep writes its outputs and plots; bad sweep input exits 2 with one line") {
  const fs::path file = scratch() / "tiny-sweep.toml";
  write(file, "[sweep]\ncases = 2\nseed = 3\nduration = 3.0\ncontrollers = [\"lqr\"]\n[ground]\nkinds = [\"piecewise\"]\n"
              "[perturbations]\ngyro_bias = [-0.01, 0.01]\n");
  const fs::path out = scratch() / "sweep-out";
  const Outcome o = twip_sim("sweep '" + file.string() + "' --jobs 2 --out '" + out.string() + "'");
  REQUIRE(o.exit_code == 0);
  CHECK(o.out.find("2 cases x 1 controllers = 2 runs") != std::string::npos);
  for (const char* f : {"sweep.json", "runs.csv", "report.md", "cases/case-0000.toml", "cases/case-0001.toml"})
    CHECK(fs::exists(out / f));
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") == 0)
    for (const char* png : {"failure_rate.png", "rms_pos_cdf.png", "worst_cases.png"}) CHECK(fs::exists(out / png));
  // AND the re-run command the report prints runs
  const Outcome rerun = twip_sim("run '" + (out / "cases" / "case-0001.toml").string() + "' --controller lqr --no-plots --out '" +
                                 (out / "rerun").string() + "'");
  CHECK(rerun.exit_code == 0);

  for (const std::string& bad : {std::string("sweep"), "sweep '" + file.string() + "' --jobs 0",
                                 "sweep '" + file.string() + "' --cases x", std::string("sweep /nonexistent/sweep.toml")}) {
    const Outcome e = twip_sim(bad);
    INFO(bad << " -> " << e.err);
    CHECK(e.exit_code == 2);
    CHECK(one_line(e.err));
  }
  write(file, "[sweep]\ncases = 2\nseed = 3\nduration = 3.0\n[ground]\nkinds = [\"piecewise\"]\n[perturbations]\nm_b = [2, 1]\n");
  const Outcome e = twip_sim("sweep '" + file.string() + "'");
  CHECK(e.exit_code == 2);
  CHECK(e.err.find(file.string() + ":8: key 'perturbations.m_b': lo must not exceed hi") != std::string::npos);
}

TEST_CASE("run --robot FILE: the scenario runs the robot file's robot with gains derived for it") {
  // GIVEN paper-sine for 3 s and the heavier, taller robot file
  const fs::path dir = scratch();
  const std::string robot = std::string(TWIP_SOURCE_DIR) + "/robots/heavy-tall.toml";
  const std::string sc = std::string(TWIP_SOURCE_DIR) + "/sim_host/scenarios/paper-sine.toml";
  // WHEN it runs with and without --robot
  const Outcome paper = twip_sim("run '" + sc + "' --controller lqr --duration 3 --no-plots --out '" + (dir / "p").string() + "'");
  const Outcome heavy = twip_sim("run '" + sc + "' --controller lqr --duration 3 --no-plots --robot '" + robot +
                                 "' --out '" + (dir / "h").string() + "'");
  INFO(paper.err << heavy.err);
  REQUIRE(paper.exit_code == 0);
  REQUIRE(heavy.exit_code == 0);
  // THEN both balance, and the runs differ (another robot, another CARE gain)
  const std::string p = slurp(dir / "p" / "paper-sine" / "lqr.csv");
  const std::string h = slurp(dir / "h" / "paper-sine" / "lqr.csv");
  CHECK(p.find(",fault,") == std::string::npos);
  CHECK(h.find(",fault,") == std::string::npos);
  CHECK(p != h);
  // AND a robot file with a mistake is one line naming it, exit 2
  write(dir / "bad.toml", "[robot]\nm_b = 26\n");
  const Outcome bad = twip_sim("run '" + sc + "' --robot '" + (dir / "bad.toml").string() + "'");
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("bad.toml:1: key 'robot.m_w': missing") != std::string::npos);
}
