#pragma once
// All of the robot's sensors as the platform would read them in one tick: the body IMU and
// the two wheel motors' feedback, assembled into the ControlLoop's SensorFrame. Every
// sensor draws from its own generator, seeded from the run seed, so a run is reproducible
// and one sensor's settings never shift another's noise.

#include <array>
#include <cstdint>
#include <optional>

#include "hal/types/sensor_frame.hpp"
#include "sim_host/plant/plant_state.hpp"
#include "sim_host/plant/sensors/imu_model.hpp"
#include "sim_host/plant/sensors/wheel_encoder_model.hpp"

namespace twip::sim {

class SensorSuite {
 public:
  struct Params {
    ImuModel::Params imu{};
    WheelEncoderModel::Params wheel{};  // the same settings for both wheels

    const char* validate() const;
  };

  SensorSuite(const Params& params, uint64_t seed);

  void reset(uint64_t seed);
  // The frame for the tick that starts in `state` (fresh flags set, no faults); a 3D plant's
  // body motion, when given, is the IMU's truth (ImuModel::update).
  SensorFrame update(const PlantState& state, const PlantKinematics& kinematics,
                     const std::optional<BodyMotion>& body = std::nullopt);

  const Params& params() const { return params_; }

 private:
  Params params_;
  ImuModel imu_;
  std::array<WheelEncoderModel, kWheelCount> wheels_;
};

}  // namespace twip::sim
