// cannelloni v2 UDP datagrams (platform/linux). The input is the datagram. Properties: an
// accepted datagram re-encodes (sequence and classic frames) to a datagram that decodes to
// the same frames; one with no skipped (FD / error) frames re-encodes to the very bytes.
#include <vector>

#include "fuzz_input.hpp"
#include "platform/linux/cannelloni_codec.hpp"

using namespace twip;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::span<const uint8_t> datagram(data, size);
  const platform::CannelloniDecoded first = platform::decode_cannelloni(datagram);
  if (!first.ok()) return 0;
  for (const hal::CanFrame& f : first.packet.frames) {
    TWIP_FUZZ_CHECK(f.dlc <= hal::kCanMaxDlc);
    TWIP_FUZZ_CHECK(f.id <= (f.extended ? hal::kCanExtendedIdMask : hal::kCanStandardIdMask));
  }
  const std::vector<uint8_t> again = platform::encode_cannelloni(first.packet.sequence, first.packet.frames);
  const platform::CannelloniDecoded second = platform::decode_cannelloni(again);
  TWIP_FUZZ_CHECK(second.ok());
  TWIP_FUZZ_CHECK(second.packet.sequence == first.packet.sequence);
  TWIP_FUZZ_CHECK(second.packet.frames == first.packet.frames);
  if (first.packet.skipped_frames == 0)
    TWIP_FUZZ_CHECK(again == std::vector<uint8_t>(datagram.begin(), datagram.end()));
  return 0;
}
