#pragma once
// What the PIL image's firmware runs with, in one place for the image (pil_main.cpp) and the
// host harness (sim_host/pil), which replays the recorded frames through a host build of the
// same FirmwareApp with the same configuration and refuses a scenario the image was not
// built for. It is what twip-fw --lockstep --scenario derives (platform/linux) for a
// scenario with the image's compiled-in robot (robots/wip-bot.toml: the paper's, 19 Nm motors,
// 8192-count encoders), such as paper-piecewise: smc-epe following the operator's speed from drive frames (the harness
// sends the scenario's [reference] speed over SLCAN), telemetry at 100 Hz, trace frames every tick.

#include <cstdint>

#include "firmware/app/firmware_app.hpp"
#include "firmware/config/param_server.hpp"
#include "firmware/loop/command.hpp"
#include "firmware/config/compiled_config.hpp"
#include "platform/qemu-netduinoplus2/ram_flash_sectors.hpp"

namespace twip::qemu {

inline constexpr ControllerKind kPilController = ControllerKind::kSmcEpe;

// The image follows the operator's drive frames (the harness sends the scenario's speed).
inline Command pil_command() {
  Command c;
  c.controller = kPilController;
  c.reference = ReferenceMode::kRemote;
  return c;
}

// The image's robot is the one it was built with (config::compiled_config, robots/wip-bot.toml
// by default); a refused header never arms.
inline app::FirmwareAppParams pil_app_params() {
  const config::CompiledConfig c = config::compiled_config();
  app::FirmwareAppParams p = config::firmware_app_params(c.config, 1.0f / static_cast<float>(TWIP_CONTROL_RATE_HZ));
  p.build_config_error = c.error;
  p.drive = pil_command();
  p.telemetry.trace = true;  // the time master logs the firmware's side from the trace
  return p;
}

// The image's parameter store and server: RAM-backed (ram_flash_sectors.hpp), two sectors of
// 64 words (the table's rows and the store's header fit), defaults the table settings of the
// app's Params (pil_app_params()). The host replay (sim_host/pil) serves the same, so it
// answers alike.
struct PilParams {
  explicit PilParams(const app::FirmwareAppParams& app) : server{flash, app::settings_of(app)} {}
  RamFlashSectors<2, 64> flash;
  config::ParamServer server;
};

}  // namespace twip::qemu
