#include "sim_host/plant/sensors/sensor_suite.hpp"

namespace twip::sim {

namespace {
enum SensorStream : uint64_t { kImuStream = 0, kLeftWheelStream = 1, kRightWheelStream = 2 };
}  // namespace

const char* SensorSuite::Params::validate() const {
  if (const char* bad = imu.validate()) return bad;
  return wheel.validate();
}

SensorSuite::SensorSuite(const Params& params, uint64_t seed)
    : params_(params),
      imu_(params.imu, derive_seed(seed, kImuStream)),
      wheels_{WheelEncoderModel(params.wheel, derive_seed(seed, kLeftWheelStream)),
              WheelEncoderModel(params.wheel, derive_seed(seed, kRightWheelStream))} {}

void SensorSuite::reset(uint64_t seed) {
  imu_.reset(derive_seed(seed, kImuStream));
  wheels_[kLeftWheel].reset(derive_seed(seed, kLeftWheelStream));
  wheels_[kRightWheel].reset(derive_seed(seed, kRightWheelStream));
}

SensorFrame SensorSuite::update(const PlantState& state, const PlantKinematics& kinematics,
                                const std::optional<BodyMotion>& body) {
  SensorFrame frame;
  frame.imu = imu_.update(state, kinematics, body);
  frame.wheel[kLeftWheel] = wheels_[kLeftWheel].update(state, -kinematics.wheel_yaw_angle_rad,
                                                      -kinematics.wheel_yaw_rate_radps);
  frame.wheel[kRightWheel] = wheels_[kRightWheel].update(state, kinematics.wheel_yaw_angle_rad,
                                                        kinematics.wheel_yaw_rate_radps);
  frame.overrun = false;
  return frame;
}

}  // namespace twip::sim
