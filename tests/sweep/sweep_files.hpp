#pragma once
// A small sweep file and a private scratch directory for the sweep tests.

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace twip::test {

inline std::filesystem::path sweep_scratch() {
  struct Scratch {
    std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("twip_sweep_test_" + std::to_string(::getpid()));
    Scratch() { std::filesystem::create_directories(dir); }
    ~Scratch() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  };
  static const Scratch scratch;
  return scratch.dir;
}

inline std::string write_sweep_file(const std::string& name, const std::string& text) {
  const auto path = sweep_scratch() / name;
  std::ofstream(path) << text;
  return path.string();
}

// 6 cases of 4 s, two controllers, every perturbation kind drawn.
inline const std::string kSmallSweep = R"([sweep]
cases = 6
seed = 7
duration = 4.0
controllers = ["lqr", "lqr-epe"]

[ground]
kinds = ["harmonic", "piecewise"]

[ground.harmonic]
terms = [1, 2]
amplitude = [0.02, 0.1]
wavelength = [2.0, 5.0]

[ground.piecewise]
segment_length = [1.0, 3.0]
slope = [-0.2, 0.2]

[perturbations]
m_b = [0.8, 1.2]
l_c = [0.8, 1.2]
I_b = [0.8, 1.2]
c_w = [0.5, 2.0]
r = [0.98, 1.02]
payload_mass = [0.0, 5.26]
payload_height = [0.0, 0.6]
gyro_bias = [-0.02, 0.02]
accel_bias = [-0.3, 0.3]
misalignment = [-0.01, 0.01]
noise = [0.5, 2.0]
latency = [0, 3]
motor_lag = [0.0, 0.005]
coulomb = [0.0, 0.3]
torque_limit = [17.0, 19.0]
speed = [0.1, 0.5]
)";

}  // namespace twip::test
