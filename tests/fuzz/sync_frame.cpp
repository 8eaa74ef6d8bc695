// SYNC (0x080). Property: an accepted frame re-encodes to the very frame.
#include "firmware/protocol/sync_frame.hpp"
#include "fuzz_input.hpp"

using namespace twip;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::FuzzInput in(data, size);
  const hal::CanFrame f = in.frame();
  if (const auto s = protocol::decode_sync(f); s.ok()) TWIP_FUZZ_CHECK(protocol::encode_sync(s.value) == f);
  return 0;
}
