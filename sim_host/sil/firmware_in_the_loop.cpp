#include "sim_host/sil/firmware_in_the_loop.hpp"

#include <string>

#include "sim_host/scenario/scenario_error.hpp"

namespace twip::sim {

bool firmware_kind(ControllerChoice choice, ControllerKind& kind) {
  switch (choice) {
    case ControllerChoice::kNone: return false;
    case ControllerChoice::kLqr: kind = ControllerKind::kLqr; return true;
    case ControllerChoice::kSmc: kind = ControllerKind::kSmc; return true;
    case ControllerChoice::kSmcEpe: kind = ControllerKind::kSmcEpe; return true;
    case ControllerChoice::kSmcEpePlus: kind = ControllerKind::kSmcEpePlus; return true;
  }
  return false;
}

FirmwareInTheLoop::Params FirmwareInTheLoop::Params::for_scenario(const Scenario& s, ControllerKind kind) {
  Params p;
  p.loop = ControlLoop::Params::for_robot(s.plant.robot.as<float>());
  p.loop.allocator.max_torque_nm = static_cast<float>(s.plant.motor.torque_limit_nm);
  p.motors = MotorDrivers::Params::with_encoder_cpr(s.sensors.wheel.counts_per_rev);
  if (const char* bad = p.motors.validate())
    throw ScenarioError(s.path + ": key 'sensors.counts_per_rev': the motor drivers reject it (" + bad + ")");
  p.loop.odometry.counts_per_rev = MotorDrivers(p.motors).wheel_counts_per_rev();
  p.command.controller = kind;
  if (s.reference.position_m) {
    p.command.reference = ReferenceMode::kPosition;
    p.command.target_pos_m = static_cast<float>(*s.reference.position_m);
  } else {
    p.command.reference = ReferenceMode::kVelocity;
  }
  p.command.target_speed_mps = static_cast<float>(s.reference.speed_mps);
  if (const char* bad = p.validate()) throw ScenarioError(s.path + ": the firmware rejects its configuration (" + bad + ")");
  return p;
}

const char* FirmwareInTheLoop::Params::validate() const {
  if (motors.validate() != nullptr) return "motors";
  if (loop.validate() != nullptr) return "loop";
  if (loop.odometry.counts_per_rev != MotorDrivers(motors).wheel_counts_per_rev()) return "loop.odometry";
  return nullptr;
}

FirmwareInTheLoop::FirmwareInTheLoop(const Params& params)
    : params_(params), drivers_(params.motors), loop_(params.loop), command_(params.command) {}

FirmwareInTheLoop::Tick FirmwareInTheLoop::step(const SensorFrame& plant_frame) {
  SensorFrame frame = plant_frame;
  frame.wheel = drivers_.report(plant_frame.wheel);

  Tick t;
  command_.request = arm_.next();
  t.out = loop_.step(frame, command_);
  arm_.saw(t.out.telemetry.mode);
  t.released = arm_.released();
  t.plant_torque_nm = t.out.actuator.enable ? drivers_.apply(t.out.actuator.torque_nm)
                                            : std::array<double, kWheelCount>{};
  return t;
}

}  // namespace twip::sim
