#include <doctest/doctest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "tests/support/test_files.hpp"

namespace fs = std::filesystem;

namespace {

fs::path scratch() { return twip::test::scratch("twip_animate_test"); }

int run(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool python_can_animate() {
  return run("/usr/bin/python3 -c 'import matplotlib, PIL' >/dev/null 2>&1") == 0;
}

// The number of frames Pillow reads back from the GIF.
int gif_frames(const fs::path& gif) {
  const fs::path n = scratch() / "frames.txt";
  run("/usr/bin/python3 -c \"from PIL import Image; print(Image.open('" + gif.string() + "').n_frames)\" >'" +
      n.string() + "'");
  const std::string s = twip::test::slurp(n);
  return s.empty() ? -1 : std::atoi(s.c_str());
}

}  // namespace

TEST_CASE("GIVEN a 1.5 s run log WHEN twip-sim animate draws it at 10 fps THEN the GIF has one frame per 0.1 s of the log") {
  if (!python_can_animate()) {
    MESSAGE("skipped: /usr/bin/python3 lacks matplotlib or PIL (apt-get install python3-matplotlib python3-pil)");
    return;
  }
  const fs::path out = scratch() / "out";
  const std::string sc = std::string(TWIP_SCENARIO_DIR) + "/slope-updown.toml";
  REQUIRE(run(std::string("'") + TWIP_SIM_EXE + "' run '" + sc + "' --controller lqr --duration 1.5 --no-plots --out '" +
              out.string() + "' >/dev/null") == 0);
  const fs::path csv = out / "slope-updown" / "lqr.csv";
  const fs::path gif = scratch() / "lqr.gif";
  REQUIRE(run(std::string("'") + TWIP_SIM_EXE + "' animate '" + csv.string() + "' --out '" + gif.string() +
              "' --fps 10 >/dev/null") == 0);
  // 1500 rows at t = 0 .. 1.499 s: frames at 0, 0.1, .., 1.4
  CHECK(gif_frames(gif) == 15);
}

TEST_CASE("GIVEN a file that is not a run log WHEN animated THEN exit 2 with a one-line reason") {
  const fs::path bad = scratch() / "bad.csv";
  { std::FILE* f = std::fopen(bad.c_str(), "w"); std::fputs("a,b\n1,2\n", f); std::fclose(f); }
  const fs::path err = scratch() / "err.txt";
  CHECK(run(std::string("'") + TWIP_SIM_EXE + "' animate '" + bad.string() + "' 2>'" + err.string() + "'") == 2);
  CHECK(twip::test::slurp(err).find("not a run log") != std::string::npos);
  CHECK(run(std::string("'") + TWIP_SIM_EXE + "' animate '" + (scratch() / "missing.csv").string() + "' 2>/dev/null") == 2);
}
