#include "sim_host/bus/bus_run.hpp"

#include <chrono>
#include <functional>
#include <stdexcept>

namespace twip::sim {

namespace {
constexpr uint32_t kStopPollUs = 50000;
}

BusRunResult run_on_bus(const Scenario& s, hal::CanBus& bus, const BusRunOptions& opt, RunLog* log) {
  const PlantBusNode::Params params = plant_node_params(s, opt.odrive);
  if (const char* bad = params.validate()) throw std::invalid_argument(std::string("bus node: bad ") + bad);
  if (const char* bad = opt.faults.validate()) throw std::invalid_argument(std::string("faults: bad ") + bad);
  PlantBusNode node(bus, params, opt.faults, s.run.seed);
  node.set_schedule(s.faults, s.plant.tick_s);
  if (opt.tap) node.set_tap(opt.tap);
  BusRunResult result;
  wait_armed(node, opt.start_timeout_us);

  BusController controller(node, opt, s);
  result.run = run_scenario(s, std::ref(controller), log);
  result.ticks_on_bus = controller.ticks();

  // End of run: NMT Stop; the firmware answers with zero torque and both drivers idle.
  node.send_stop();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::microseconds(opt.firmware_timeout_us);
  while (!node.idled() && std::chrono::steady_clock::now() < deadline) node.take_one(kStopPollUs);
  result.firmware_idled = node.idled();
  result.bus = node.counters();
  return result;
}

}  // namespace twip::sim
