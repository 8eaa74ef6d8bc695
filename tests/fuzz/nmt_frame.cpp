// CANopen NMT (0x000). Property: an accepted frame re-encodes to the very frame, and its
// command is one the protocol defines.
#include "firmware/protocol/nmt_frame.hpp"
#include "fuzz_input.hpp"

using namespace twip;
using protocol::NmtCommand;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::FuzzInput in(data, size);
  const hal::CanFrame f = in.frame();
  if (const auto n = protocol::decode_nmt(f); n.ok()) {
    const NmtCommand c = n.value.command;
    TWIP_FUZZ_CHECK(c == NmtCommand::kStart || c == NmtCommand::kStop || c == NmtCommand::kPreOperational ||
                    c == NmtCommand::kResetNode || c == NmtCommand::kResetCommunication);
    TWIP_FUZZ_CHECK(protocol::encode_nmt(n.value) == f);
  }
  return 0;
}
