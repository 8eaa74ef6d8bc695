#include "sim_host/sil/firmware_in_the_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "firmware/control/sliding_surface.hpp"
#include "sim_host/scenario/scenario_error.hpp"
#include "sim_host/tools/lqr_design/lqr_design.hpp"

namespace twip::sim {

namespace {
std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// Why the controllers cannot run on `robot` ("" when they can), with the limit crossed.
std::string surface_rejection(const char* mode, const RobotParams& robot, const Smc::Params& smc) {
  const char* field = smc.validate();
  if (field == nullptr) return "";
  const std::string name = std::string(mode) + "." + field;
  const SurfaceCheck k = check_surface(robot, smc.surface());
  const std::string f(field);
  if (f == "c2" && !(smc.c2 > k.c2_singular))
    return name + " = " + number(smc.c2) + " must exceed (m11 + m12) / (m22 + m12) = " + number(k.c2_singular) +
           " of this robot (else c g-hat changes sign at upright and the zero dynamics are unstable)";
  if (f == "c2")
    return name + " = " + number(smc.c2) + ": c g-hat is singular at " + number(k.singular_tilt_rad * 57.29578) +
           " deg of tilt, inside min_singular_tilt " + number(smc.min_singular_tilt_rad * 57.29578) + " deg";
  if (f == "c1")
    return name + " = " + number(smc.c1) + " must exceed " + number(k.c1_min) +
           " for this robot (else the zero dynamics are unstable)";
  return name + " is rejected";
}

std::string controller_rejection(const RobotParams& robot, const Controllers::Params& c) {
  if (std::string why = surface_rejection("smc", robot, c.smc); !why.empty()) return why;
  if (std::string why = surface_rejection("smc_epe", robot, c.smc_epe.smc); !why.empty()) return why;
  if (const char* bad = c.lqr.validate())
    return std::string("lqr.") + bad + " does not stabilise this robot at upright";
  if (const char* bad = c.lqr_epe.validate())
    return std::string("lqr_epe.") + bad + " does not stabilise this robot at upright";
  return "";
}

}  // namespace

FirmwareInTheLoop::Params FirmwareInTheLoop::Params::for_scenario(const Scenario& s, ControllerKind kind) {
  Params p;
  const RobotParams robot = s.firmware_robot.as<float>();
  p.loop = ControlLoop::Params::for_robot(robot);
  // The compiled-in LQR set is for lqr_gains::kRobot; any other robot gets its own CARE design.
  try {
    p.loop.controllers.set_balance_gain(lqr::balance_gain_for(robot));
  } catch (const std::runtime_error& e) {
    throw ScenarioError(s.path + ": [robot]: no LQR design for this robot (" + e.what() + ")");
  }
  if (const std::string why = controller_rejection(robot, p.loop.controllers); !why.empty())
    throw ScenarioError(s.path + ": [robot]: " + why);
  p.loop.allocator.max_torque_nm = static_cast<float>(s.plant.motor.torque_limit_nm);
  p.motors = MotorDrivers::Params::with_encoder_cpr(s.sensors.wheel.counts_per_rev);
  if (const char* bad = p.motors.validate())
    throw ScenarioError(s.path + ": key 'sensors.counts_per_rev': the motor drivers reject it (" + bad + ")");
  p.loop.odometry.counts_per_rev = MotorDrivers(p.motors).wheel_counts_per_rev();
  p.command.controller = kind;
  if (s.commands_given) {
    p.command.reference = ReferenceMode::kRemote;
  } else if (s.reference.position_m) {
    p.command.reference = ReferenceMode::kPosition;
    p.command.target_pos_m = static_cast<float>(*s.reference.position_m);
  } else {
    p.command.reference = ReferenceMode::kVelocity;
  }
  p.command.target_speed_mps = static_cast<float>(s.reference.speed_mps);
  p.command.target_yaw_rate_radps = static_cast<float>(s.reference.yaw_rate_at(0.0));
  if (const char* bad = p.validate()) throw ScenarioError(s.path + ": the firmware rejects its configuration (" + bad + ")");
  return p;
}

const char* FirmwareInTheLoop::Params::validate() const {
  if (motors.validate() != nullptr) return "motors";
  if (loop.validate() != nullptr) return "loop";
  if (loop.odometry.counts_per_rev != MotorDrivers(motors).wheel_counts_per_rev()) return "loop.odometry";
  return nullptr;
}

void set_app_rate(app::FirmwareAppParams& a, uint32_t rate_hz) {
  a.motors.heartbeat_timeout_ticks = std::max<uint32_t>(3, rate_hz * 3 / 10);  // 300 ms
  a.telemetry.every_ticks = std::max<uint32_t>(1, rate_hz / 100);               // 100 Hz
}

app::FirmwareAppParams FirmwareInTheLoop::Params::app(uint32_t rate_hz) const {
  app::FirmwareAppParams a;
  a.loop = loop;
  a.motors.motor = {motors.left, motors.right};
  a.drive = command;
  set_app_rate(a, rate_hz);
  a.telemetry.trace = true;
  return a;
}

namespace {

PlantBusNode::Params checked_node(const Scenario& s) {
  // The emulated drivers run the generation the firmware's drivers are configured for (app()).
  const PlantBusNode::Params p = plant_node_params(s, app::CanSimpleMotorsParams{}.generation);
  if (const char* bad = p.validate()) throw std::invalid_argument(std::string("bus node: bad ") + bad);
  return p;
}

app::FirmwareAppParams checked_app(const FirmwareInTheLoop::Params& p) {
  const auto rate_hz = static_cast<uint32_t>(std::lround(1.0 / static_cast<double>(p.loop.dt_s)));
  app::FirmwareAppParams a = p.app(rate_hz);
  if (const char* bad = a.validate()) throw std::invalid_argument(std::string("firmware app: bad ") + bad);
  return a;
}

}  // namespace

FirmwareInTheLoop::FirmwareInTheLoop(const Scenario& scenario, const Params& params)
    : params_(params),
      reference_(scenario.reference),
      oracle_slope_(scenario.oracle_slope),
      app_(bus_.firmware(), checked_app(params)),
      node_(bus_.plant(), checked_node(scenario), BusFaults{}, scenario.run.seed),
      controller_(node_, options_, scenario) {
  node_.set_schedule(scenario.faults, scenario.plant.tick_s);
  app_.start();
  node_.drain();
  if (!node_.armed()) throw std::logic_error("in-process firmware: the drivers were not armed at start");
  bus_.plant().on_empty([this] { run_firmware(); });
}

void FirmwareInTheLoop::run_firmware() {
  uint32_t tick = 0;
  while (!stopped_) {
    switch (app_.wait_sync(0, tick)) {
      case app::SyncWait::kSync:
        out_ = app_.step(hal::LoopTiming{}, false);
        break;
      case app::SyncWait::kStopped:
        app_.stop();
        stopped_ = true;
        return;
      case app::SyncWait::kTimeout:
      case app::SyncWait::kBusError:
        return;
    }
  }
}

TickDecision FirmwareInTheLoop::step(const SensorFrame& plant_frame, double t_s, const PlantState& plant,
                                     const PlantKinematics& kin) {
  Command drive = params_.command;
  drive.target_yaw_rate_radps = static_cast<float>(reference_.yaw_rate_at(t_s));
  drive.slope_override = oracle_slope_;
  drive.slope_override_rad = oracle_slope_ ? static_cast<float>(kin.alpha_rad) : 0.0f;
  app_.set_drive(drive);
  return controller_(plant_frame, t_s, plant, kin);
}

}  // namespace twip::sim
