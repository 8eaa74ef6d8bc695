// The default study of issue 4 at its full durations (it runs in about a second): no falls,
// the summary's exact keys and the run-log columns hold finite numbers, runs are byte for
// byte reproducible, and lqr-epe beats lqr, smc and smc-epe on every study.

#include <doctest/doctest.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "sim_host/cli/study.hpp"
#include "sim_host/report/run_log.hpp"
#include "sim_host/report/study_reading.hpp"
#include "tests/support/test_files.hpp"

namespace fs = std::filesystem;
using namespace twip::sim;

namespace {

fs::path scratch() { return twip::test::scratch("twip_study_test"); }
using twip::test::slurp;

struct Study {
  std::vector<RunMetrics> runs;
  fs::path out;
};

Study run_default(const std::string& name, int threads) {
  StudySpec spec = default_study(TWIP_SCENARIO_DIR);
  spec.out_dir = (scratch() / name).string();
  spec.threads = threads;
  Study s;
  s.runs = run_study(spec);
  s.out = spec.out_dir;
  return s;
}

const Study& study() {
  static const Study s = run_default("a", 0);
  return s;
}

const std::vector<std::string> kScenarios = {"paper-sine", "paper-piecewise", "slope-updown", "turn-sine"};
const std::vector<std::string> kControllers = {"lqr", "smc", "smc-epe", "lqr-epe"};

}  // namespace

TEST_CASE("the default study runs every controller on every scenario and none falls with 2 x 19 N m") {
  const Study& s = study();
  REQUIRE(s.runs.size() == 16);
  for (std::size_t i = 0; i < s.runs.size(); ++i) {
    const RunMetrics& m = s.runs[i];
    INFO(m.scenario << "/" << m.controller);
    CHECK(m.scenario == kScenarios[i / 4]);
    CHECK(m.controller == kControllers[i % 4]);
    CHECK_FALSE(m.fell);
    for (double v : {m.duration_s, m.rms_pos_err_m, m.max_pos_err_m, m.rms_vel_err_mps, m.max_vel_err_mps,
                     m.max_abs_tilt_rad, m.rms_torque_nm, m.torque_tv_nmps, m.sat_fraction, m.rms_slope_err_rad}) {
      CHECK(std::isfinite(v));
      CHECK(v >= 0.0);
    }
    CHECK(m.max_abs_tilt_rad < 0.8);  // never near the supervisor's tilt limit
  }
}

TEST_CASE("summary.json has the DESIGN.md keys, in order, then window_s and issue 12's, for every run") {
  const std::string json = slurp(study().out / "summary.json");
  REQUIRE(json.starts_with("{\"runs\": ["));
  const std::vector<std::string> keys = {"scenario", "controller", "fell", "duration_s", "rms_pos_err_m",
                                         "max_pos_err_m", "rms_vel_err_mps", "max_vel_err_mps",
                                         "max_abs_tilt_rad", "rms_torque_nm", "torque_tv_nmps", "sat_fraction",
                                         "rms_slope_err_rad", "window_s", "ran_away", "left_ground", "stopped",
                                         "slope_hold_max_s", "slope_settle_max_s"};
  std::istringstream lines(json);
  std::string line;
  int runs = 0;
  while (std::getline(lines, line)) {
    if (!line.starts_with("  {")) continue;
    ++runs;
    // Every "key": of the line, in order, and nothing else.
    std::vector<std::string> found;
    for (std::size_t p = line.find("\"", 0); p != std::string::npos; p = line.find("\"", p + 1)) {
      const std::size_t end = line.find("\"", p + 1);
      if (end != std::string::npos && end + 1 < line.size() && line[end + 1] == ':') found.push_back(line.substr(p + 1, end - p - 1));
      p = end;
    }
    CHECK(found == keys);
    // null only where a key does not apply: the corner settling time off piecewise ground
    const bool piecewise = line.find("paper-piecewise") != std::string::npos || line.find("slope-updown") != std::string::npos;
    CHECK((line.find("null") == std::string::npos) == piecewise);
    CHECK(line.find("\"ran_away\": false") != std::string::npos);
    CHECK(line.find("\"left_ground\": false") != std::string::npos);
  }
  CHECK(runs == 16);
}

TEST_CASE("every run log has the DESIGN.md header and finite numbers in every row") {
  for (const std::string& sc : kScenarios) {
    for (const std::string& c : kControllers) {
      INFO(sc << "/" << c);
      std::istringstream csv(slurp(study().out / sc / (c + ".csv")));
      std::string line;
      std::getline(csv, line);
      CHECK(line == kRunLogHeader);
      int rows = 0;
      bool finite = true;
      while (std::getline(csv, line)) {
        ++rows;
        const char* p = line.data();
        const char* end = line.data() + line.size();
        for (int col = 0; col < 16; ++col) {
          double v = 0.0;
          const auto res = std::from_chars(p, end, v);
          finite = finite && res.ec == std::errc{} && std::isfinite(v) && res.ptr < end && *res.ptr == ',';
          p = res.ptr + 1;
        }
        // mode, then the 7 steering columns, then the failure verdict: every tick balances,
        // judged upright by the failure monitor
        const std::string_view mode = "balance,";
        finite = finite && std::string_view(p, static_cast<std::size_t>(end - p)).starts_with(mode);
        p += mode.size();
        for (int col = 0; col < 7 && finite; ++col) {
          double v = 0.0;
          const auto res = std::from_chars(p, end, v);
          finite = res.ec == std::errc{} && std::isfinite(v) && res.ptr < end && *res.ptr == ',';
          p = res.ptr + 1;
        }
        finite = finite && std::string_view(p, static_cast<std::size_t>(end - p)) == "none";
      }
      CHECK(finite);
      CHECK(rows >= 30000);
    }
  }
}

TEST_CASE("the study is reproducible byte for byte, whatever the thread count") {
  const Study again = run_default("b", 1);
  CHECK(slurp(again.out / "summary.json") == slurp(study().out / "summary.json"));
  for (const std::string& sc : kScenarios)
    for (const std::string& c : kControllers) {
      INFO(sc << "/" << c);
      CHECK(slurp(again.out / sc / (c + ".csv")) == slurp(study().out / sc / (c + ".csv")));
    }
}

namespace {
const RunMetrics& run_of(const std::string& scenario, const std::string& controller) {
  for (const RunMetrics& m : study().runs)
    if (m.scenario == scenario && m.controller == controller) return m;
  FAIL("no run " << scenario << "/" << controller);
  return study().runs.front();
}
}  // namespace

TEST_CASE("the paper's law, smc-epe, beats lqr and smc on RMS position error on every study") {
  // Issue 12's target (seeds 1-8, README): on paper-sine it used to be x0.94-1.06 of LQR,
  // because slew-limited ticks froze the slope EKF.
  for (const std::string& sc : kScenarios) {
    INFO(sc);
    const RunMetrics& epe = run_of(sc, "smc-epe");
    CHECK_FALSE(epe.fell);
    CHECK(epe.rms_pos_err_m < run_of(sc, "lqr").rms_pos_err_m);
    CHECK(epe.rms_pos_err_m < run_of(sc, "smc").rms_pos_err_m);
  }
}

TEST_CASE("the best mode on every study is lqr-epe, with less torque variation than smc-epe; on the sines it also "
          "has the lowest velocity error, on the ramps and corners it pays for its lean lead in velocity") {
  // Seed 1 (README): with the lean lead and the lean scale (2026-12-22) lqr-epe's RMS position
  // error is 0.090 / 0.056 / 0.040 / 0.086 m on paper-sine / piecewise / updown / turn-sine,
  // against smc-epe's 0.095 / 0.075 / 0.044 / 0.095 (before the lead lqr-epe had 0.145 on
  // paper-sine and smc-epe led there and on the ramps). Its RMS velocity error on the sines is
  // 0.049 against smc-epe's 0.073; on the piecewise ground and the ramps it is 1.07x and 1.25x
  // LQR's (0.095 / 0.096 against 0.089 / 0.077 m/s), where it used to tie LQR's.
  for (const std::string& sc : kScenarios) {
    INFO(sc);
    const RunMetrics& plus = run_of(sc, "lqr-epe");
    const RunMetrics& epe = run_of(sc, "smc-epe");
    const RunMetrics& lqr = run_of(sc, "lqr");
    CHECK_FALSE(plus.fell);
    CHECK(plus.torque_tv_nmps < epe.torque_tv_nmps);
    CHECK(plus.rms_pos_err_m < lqr.rms_pos_err_m);
    CHECK(plus.rms_pos_err_m < run_of(sc, "smc").rms_pos_err_m);
    CHECK(plus.rms_pos_err_m < epe.rms_pos_err_m);
    if (sc == "paper-sine" || sc == "turn-sine") {
      for (const char* other : {"lqr", "smc", "smc-epe"}) CHECK(plus.rms_vel_err_mps < run_of(sc, other).rms_vel_err_mps);
    } else {
      // LQR keeps the lowest velocity error on the corners and ramps
      CHECK(lqr.rms_vel_err_mps < plus.rms_vel_err_mps);
      CHECK(plus.rms_vel_err_mps < 1.3 * lqr.rms_vel_err_mps);
    }
    if (sc == "slope-updown") CHECK(epe.rms_vel_err_mps < 1.10 * lqr.rms_vel_err_mps);
  }
}

TEST_CASE("the slope estimate follows the ground under every controller: RMS slope error below 5 deg on every study") {
  // A slew-limited tick no longer freezes the EKF (the torque sent is the torque applied): SMC's
  // chattering meets the 1000 N m/s slew limit on 16 % of its ticks on paper-sine, which used to
  // discard 94 % of the EKF's windows and hold the estimate for seconds (14 deg RMS, now 3.0).
  for (const RunMetrics& r : study().runs) {
    INFO(r.scenario << " " << r.controller);
    CHECK(r.rms_slope_err_rad < 5.0 * 3.14159265358979 / 180.0);
    if (r.scenario == "paper-sine") CHECK(r.rms_slope_err_rad < 3.5 * 3.14159265358979 / 180.0);
  }
}
