// The operator's drive-command frame (0x090) and the firmware app's OperatorLink, fed a
// frame sequence with a tick (command()) after any frame whose tick byte has bit 7 set.
// Properties: an accepted frame re-encodes to the very frame (decode -> encode); a frame
// that does not decode leaves the link's state as it was (compared on copies: the next two
// ticks' commands and freshness) and is counted under exactly one reason; an applied
// command is within the protocol's limits.
#include <cmath>

#include "firmware/app/operator_link.hpp"
#include "firmware/protocol/drive_command.hpp"
#include "fuzz_input.hpp"

using namespace twip;

namespace {

bool same_command(const Command& a, const Command& b) {
  return a.request == b.request && a.controller == b.controller && a.reference == b.reference &&
         a.target_speed_mps == b.target_speed_mps && a.target_yaw_rate_radps == b.target_yaw_rate_radps &&
         a.target_pos_m == b.target_pos_m && a.remote_speed_mps == b.remote_speed_mps &&
         a.remote_yaw_rate_radps == b.remote_yaw_rate_radps && a.remote_fresh == b.remote_fresh;
}

bool same_state(const app::OperatorLink& a, const app::OperatorLink& b) {
  app::OperatorLink ca = a, cb = b;
  for (int tick = 0; tick < 2; ++tick) {
    if (ca.fresh() != cb.fresh() || !same_command(ca.command(Command{}), cb.command(Command{}))) return false;
  }
  return true;
}

uint32_t rejections(const app::OperatorLinkCounters& c) {
  return c.bad_checksum + c.out_of_range + c.bad_format + c.repeated_counter + c.skipped_counter;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::FuzzInput in(data, size);
  app::OperatorLink link{app::OperatorLink::Params{}};
  while (!in.empty()) {
    const bool tick_after = (in.u8() & 0x80u) != 0;
    const hal::CanFrame f = in.frame();
    const auto decoded = protocol::decode_drive_command(f);
    if (decoded.ok()) {
      TWIP_FUZZ_CHECK(protocol::encode_drive_command(decoded.value) == f);
      TWIP_FUZZ_CHECK(std::fabs(decoded.value.speed_mps) <= protocol::kMaxDriveSpeedMps);
      TWIP_FUZZ_CHECK(std::fabs(decoded.value.yaw_rate_radps) <= protocol::kMaxDriveYawRateRadps);
    }
    const app::OperatorLink before = link;
    const app::OperatorLinkCounters counted = link.counters();
    link.accept(f);
    const uint32_t applied = link.counters().applied - counted.applied;
    const uint32_t rejected = rejections(link.counters()) - rejections(counted);
    TWIP_FUZZ_CHECK(applied + rejected == 1);
    if (!decoded.ok()) {
      TWIP_FUZZ_CHECK(applied == 0);
      TWIP_FUZZ_CHECK(same_state(before, link));
    }
    if (tick_after) {
      const Command c = link.command(Command{});
      TWIP_FUZZ_CHECK(std::fabs(c.remote_speed_mps) <= protocol::kMaxDriveSpeedMps);
      TWIP_FUZZ_CHECK(std::fabs(c.remote_yaw_rate_radps) <= protocol::kMaxDriveYawRateRadps);
    }
  }
  return 0;
}
