// SLCAN (platform/stm32f4): the input is a serial byte stream, cut into lines by the
// LineReader and decoded by decode_line. Properties: a line never exceeds an SLCAN line; a
// decoded frame re-encodes to a line that decodes to the same frame (decode -> encode ->
// decode), ending in CR.
#include "firmware/protocol/slcan_codec.hpp"
#include "fuzz_input.hpp"
#include "platform/stm32f4/slcan_line_reader.hpp"

using namespace twip;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  slcan::LineReader reader;
  for (size_t i = 0; i < size; ++i) {
    if (!reader.push(data[i])) continue;
    TWIP_FUZZ_CHECK(reader.size() < slcan::kMaxLineBytes);
    const slcan::DecodedLine first = slcan::decode_line(reader.line(), reader.size());
    if (!first.ok() || first.kind != slcan::LineKind::kFrame) continue;
    TWIP_FUZZ_CHECK(first.frame.dlc <= hal::kCanMaxDlc);
    const slcan::Line line = slcan::encode_frame(first.frame);
    TWIP_FUZZ_CHECK(line.size > 0 && line.bytes[line.size - 1] == slcan::kEndOfLine);
    const slcan::DecodedLine second = slcan::decode_line(line.bytes.data(), line.size - 1);
    TWIP_FUZZ_CHECK(second.ok() && second.kind == slcan::LineKind::kFrame);
    TWIP_FUZZ_CHECK(second.frame == first.frame);
  }
  return 0;
}
