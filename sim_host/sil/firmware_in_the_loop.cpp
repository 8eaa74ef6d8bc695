#include "sim_host/sil/firmware_in_the_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "firmware/config/param_table.hpp"
#include "sim_host/scenario/scenario_error.hpp"
#include "sim_host/tools/lqr_design/lqr_design.hpp"

namespace twip::sim {

namespace {

PlantBusNode::Params checked_node(const Scenario& s, protocol::odrive::Generation generation) {
  // The emulated drivers run the generation the firmware's drivers are configured for (app()).
  const PlantBusNode::Params p = plant_node_params(s, generation);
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
      node_(bus_.plant(), checked_node(scenario, params.config.odrive), BusFaults{}, scenario.run.seed),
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
