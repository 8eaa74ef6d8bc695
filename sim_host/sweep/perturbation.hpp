#pragma once
// The quantities a robustness sweep perturbs (issue 12), one CSV column each, with the value
// that means "as nominal". Robot mismatches are PLANT-ONLY ([plant_robot]): the firmware keeps
// the nominal robot it was built for. Factors multiply the nominal robot's value.

#include <array>
#include <cstddef>

namespace twip::sim {

enum class Perturbation : std::size_t {
  kMb, kLc, kIb, kCw, kR,               // plant-only robot factors
  kPayloadMass, kPayloadHeight,         // a point payload on the body axis (payload.hpp)
  kGyroBiasX, kGyroBiasY, kGyroBiasZ,   // rad/s, drawn per axis
  kAccelBiasX, kAccelBiasY, kAccelBiasZ,// m/s^2, drawn per axis
  kMisalignment,                        // rad, IMU pitched on its mount
  kNoise,                               // scale of every sensor noise
  kLatency,                             // IMU ticks (integer)
  kMotorLag,                            // s, first-order torque lag
  kCoulomb,                             // N m per motor
  kTorqueLimit,                         // N m per motor
  kSpeed,                               // m/s, the reference speed
  kCount
};
inline constexpr std::size_t kPerturbationCount = static_cast<std::size_t>(Perturbation::kCount);

struct PerturbationInfo {
  const char* column;  // CSV column and sweep.json name
  const char* key;     // the sweep file's [perturbations] key (axes share one)
  const char* unit;
  double nominal;      // the value when the file declares no range
  bool integer;        // drawn as an integer in [lo, hi]
};

// Indexed by Perturbation.
const std::array<PerturbationInfo, kPerturbationCount>& perturbation_table();
inline const PerturbationInfo& info(Perturbation p) { return perturbation_table()[static_cast<std::size_t>(p)]; }

using PerturbationValues = std::array<double, kPerturbationCount>;

}  // namespace twip::sim
