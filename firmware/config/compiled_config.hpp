#pragma once
// The configuration an image is built with: the robot file the build names, turned into a
// generated header (twip-robot-header) that compiled_config.cpp includes. The board and the
// PIL image boot with it when the parameter store holds no valid copy.
//
//   const twip::config::CompiledConfig c = twip::config::compiled_config();
//   if (c.error == nullptr) use(c.config);  // else the header does not fit this table
//
// CMake cache variable TWIP_ROBOT_HEADER picks the header (default
// firmware/config/generated/wip_bot.hpp, from robots/wip-bot.toml); `toolchain/dev.sh board
// ROBOT.toml` generates one and builds the board image with it.

#include "firmware/config/firmware_config.hpp"

namespace twip::config {

struct CompiledConfig {
  FirmwareConfig config{};        // the header's values; the table defaults when error is set
  const char* source = "";        // the robot file the header was generated from
  const char* error = nullptr;    // nullptr, "schema" (made for another table layout), or the
                                  // first field whose value the table or validate() refuses
};

CompiledConfig compiled_config();

}  // namespace twip::config
