// The firmware's parameter server fed a sequence of request frames, each with a mode byte
// (bit 0: STANDBY; bit 1: the frame keeps its own id, else it is sent at the request id;
// bit 2: the flash loses power during the next operations; bit 3: reboot before it).
// Properties: the running set always passes validate(); a frame not answered, or answered
// with a refusal, leaves the running set as it was; the running set changes only by a
// commit or reset answered ok in STANDBY; every answer decodes and echoes the seq; a reboot
// runs a set that passes validate().
#include <memory>

#include "firmware/config/param_server.hpp"
#include "firmware/protocol/can_id_map.hpp"
#include "fuzz_input.hpp"
#include "tests/config/fake_flash.hpp"

using namespace twip;
using config::ParamServer;
using protocol::ParamOp;
using protocol::ParamReason;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::FuzzInput in(data, size);
  test::FakeFlash flash(2, 128);
  auto server = std::make_unique<ParamServer>(flash, config::FirmwareConfig{});
  server->boot();
  for (int step = 0; step < 64 && !in.empty(); ++step) {
    const uint8_t mode = in.u8();
    hal::CanFrame f = in.frame();
    if ((mode & 2u) == 0) {
      f.id = protocol::kParamRequestId;
      f.extended = false;
    }
    if (mode & 4u) flash.cut_power_after(mode >> 4);
    if (mode & 8u) {
      flash.power_on();
      server = std::make_unique<ParamServer>(flash, config::FirmwareConfig{});
      server->boot();
      TWIP_FUZZ_CHECK(config::validate(server->booted()) == nullptr);
      TWIP_FUZZ_CHECK(ParamServer::same(server->booted(), server->running()));
    }
    const bool standby = (mode & 1u) != 0;
    const config::FirmwareConfig before = server->running();
    const uint32_t malformed = server->counters().malformed;
    hal::CanFrame answer;
    const bool answered = server->handle(f, standby, answer);
    const bool changed = !ParamServer::same(before, server->running());
    if (!answered) {
      TWIP_FUZZ_CHECK(!changed);
      TWIP_FUZZ_CHECK(server->counters().malformed == malformed + 1);
      continue;
    }
    const auto r = protocol::decode_param_response(answer);
    TWIP_FUZZ_CHECK(r.ok());
    TWIP_FUZZ_CHECK(r.value.seq == f.data[1]);
    if (r.value.reason != ParamReason::kOk) TWIP_FUZZ_CHECK(!changed);
    if (changed) {
      TWIP_FUZZ_CHECK(standby);
      TWIP_FUZZ_CHECK(r.value.op == ParamOp::kCommit || r.value.op == ParamOp::kReset);
    }
    TWIP_FUZZ_CHECK(config::validate(server->running()) == nullptr);
  }
  return 0;
}
