#include "firmware/protocol/slcan_codec.hpp"

namespace twip::slcan {

namespace {

constexpr char kHexDigits[] = "0123456789ABCDEF";
constexpr size_t kTimestampDigits = 4;
constexpr uint32_t kTimestampWrapMs = 60000;  // the LAWICEL timestamp counts ms within a minute

Line command(char c) {
  Line line;
  line.bytes[line.size++] = c;
  line.bytes[line.size++] = kEndOfLine;
  return line;
}

// The value of one hex digit, or -1.
int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// `digits` hex digits at `text` into `value`; false on a non-hex character.
bool parse_hex(const char* text, size_t digits, uint32_t& value) {
  value = 0;
  for (size_t i = 0; i < digits; ++i) {
    const int v = hex_value(text[i]);
    if (v < 0) return false;
    value = (value << 4) | static_cast<uint32_t>(v);
  }
  return true;
}

void put_hex(Line& line, uint32_t value, size_t digits) {
  for (size_t i = digits; i-- > 0;) line.bytes[line.size++] = kHexDigits[(value >> (4 * i)) & 0xFu];
}

DecodedLine failure(LineError error) {
  DecodedLine d;
  d.error = error;
  return d;
}

DecodedLine decode_frame(const char* line, size_t size, bool extended, bool remote) {
  const size_t id_digits = extended ? 8 : 3;
  if (size < 1 + id_digits + 1) return failure(LineError::kWrongLength);
  DecodedLine d;
  d.frame.extended = extended;
  d.frame.remote = remote;
  uint32_t id = 0;
  uint32_t dlc = 0;
  if (!parse_hex(line + 1, id_digits, id) || !parse_hex(line + 1 + id_digits, 1, dlc) ||
      dlc > hal::kCanMaxDlc) {
    return failure(LineError::kBadHex);
  }
  if (id > (extended ? hal::kCanExtendedIdMask : hal::kCanStandardIdMask)) {
    return failure(LineError::kIdOutOfRange);
  }
  const size_t data_digits = remote ? 0 : 2 * dlc;
  const size_t frame_chars = 1 + id_digits + 1 + data_digits;
  if (size != frame_chars && size != frame_chars + kTimestampDigits) return failure(LineError::kWrongLength);
  if (size == frame_chars + kTimestampDigits) {
    uint32_t ms = 0;
    if (!parse_hex(line + frame_chars, kTimestampDigits, ms)) return failure(LineError::kBadHex);
    if (ms >= kTimestampWrapMs) return failure(LineError::kBadHex);
    d.has_timestamp = true;
    d.timestamp_ms = static_cast<uint16_t>(ms);
  }
  d.frame.id = id;
  d.frame.dlc = static_cast<uint8_t>(dlc);
  const char* data = line + 1 + id_digits + 1;
  for (size_t i = 0; i < data_digits / 2; ++i) {
    uint32_t byte = 0;
    if (!parse_hex(data + 2 * i, 2, byte)) return failure(LineError::kBadHex);
    d.frame.data[i] = static_cast<uint8_t>(byte);
  }
  return d;
}

}  // namespace

const char* to_string(LineError error) {
  switch (error) {
    case LineError::kNone: return "ok";
    case LineError::kUnknownCommand: return "unknown command";
    case LineError::kBadHex: return "bad hex digit";
    case LineError::kIdOutOfRange: return "id out of range";
    case LineError::kWrongLength: return "wrong length";
  }
  return "unknown error";
}

Line encode_frame(const hal::CanFrame& frame) {
  Line line;
  const uint32_t id_mask = frame.extended ? hal::kCanExtendedIdMask : hal::kCanStandardIdMask;
  if (frame.dlc > hal::kCanMaxDlc || frame.id > id_mask) return line;
  line.bytes[line.size++] = frame.extended ? (frame.remote ? 'R' : 'T') : (frame.remote ? 'r' : 't');
  put_hex(line, frame.id, frame.extended ? 8 : 3);
  put_hex(line, frame.dlc, 1);
  if (!frame.remote) {
    for (size_t i = 0; i < frame.dlc; ++i) put_hex(line, frame.data[i], 2);
  }
  line.bytes[line.size++] = kEndOfLine;
  return line;
}

DecodedLine decode_line(const char* line, size_t size) {
  DecodedLine d;
  if (size == 0) {
    d.kind = LineKind::kAccepted;
    return d;
  }
  switch (line[0]) {
    case 't': return decode_frame(line, size, false, false);
    case 'T': return decode_frame(line, size, true, false);
    case 'r': return decode_frame(line, size, false, true);
    case 'R': return decode_frame(line, size, true, true);
    case 'z':
    case 'Z':
      if (size != 1) return failure(LineError::kWrongLength);
      d.kind = LineKind::kQueued;
      return d;
    case kErrorReply:
      if (size != 1) return failure(LineError::kWrongLength);
      d.kind = LineKind::kError;
      return d;
    case 'V':
    case 'v':
    case 'N':
    case 'F':
      d.kind = LineKind::kStatus;
      return d;
    default: return failure(LineError::kUnknownCommand);
  }
}

char bitrate_code(uint32_t bitrate) {
  constexpr uint32_t kRates[] = {10000, 20000, 50000, 100000, 125000, 250000, 500000, 800000, 1000000};
  for (size_t i = 0; i < sizeof kRates / sizeof kRates[0]; ++i) {
    if (kRates[i] == bitrate) return static_cast<char>('0' + i);
  }
  return 0;
}

Line encode_close() { return command('C'); }
Line encode_open() { return command('O'); }

Line encode_bitrate(uint32_t bitrate) {
  const char code = bitrate_code(bitrate);
  if (code == 0) return Line{};
  Line line = command('S');
  line.bytes[1] = code;
  line.bytes[2] = kEndOfLine;
  line.size = 3;
  return line;
}

}  // namespace twip::slcan
