#pragma once
// SLCAN, the LAWICEL CAN232/CANUSB ASCII protocol, as used by slcand and most USB-CAN
// adapters: one frame per line, hex digits, ended by CR.
//   tIIILDD..[SSSS]\r   standard data frame (3 hex id, 1 digit dlc, 2 hex per byte), then
//                       the 4-hex-digit millisecond timestamp an adapter adds after Z1
//   TIIIIIIIILDD..[SSSS]\r  extended data frame (8 hex id)
//   rIIIL[SSSS]\r / RIIIIIIIIL[SSSS]\r  remote frames (no data)
//   \r                  "command accepted"; z\r / Z\r "frame queued" (t / T acknowledged)
//   \a (BEL)            "error": the adapter refused the last command; no CR follows it.
//                       Like Linux's slcan driver, a BEL also ends a line as CR does.
//   V.., v.., N.., F..  an adapter's version, serial number and status-flag replies
// The host opens an adapter's channel as Linux's slcan does: C (close), S<n> (bit rate),
// O (open) before frames, C at the end.
// Encoding writes upper-case hex, as the LAWICEL manual does; decoding accepts either case.
// Pure functions: no heap, no I/O, usable on the board and on the host.

#include <array>
#include <cstddef>
#include <cstdint>

#include "hal/can_frame.hpp"

namespace twip::slcan {

inline constexpr char kEndOfLine = '\r';
inline constexpr char kErrorReply = '\a';
// The longest line: 'T', 8 id digits, dlc, 16 data digits, 4 timestamp digits, CR.
inline constexpr size_t kMaxLineBytes = 31;

struct Line {
  std::array<char, kMaxLineBytes> bytes{};
  size_t size = 0;  // 0: the frame could not be encoded (id beyond its format, dlc > 8)
};

// The line (CR included) that carries `frame`.
Line encode_frame(const hal::CanFrame& frame);

enum class LineKind : uint8_t {
  kFrame = 0,     // t, T, r, R: `frame` holds it
  kAccepted = 1,  // an empty line: the adapter accepted a command
  kQueued = 2,    // z or Z: the adapter queued a transmitted frame
  kError = 3,     // BEL: the adapter refused a command
  kStatus = 4,    // V, v, N or F: a version, serial number or status-flag reply (skipped)
};

enum class LineError : uint8_t {
  kNone = 0,
  kUnknownCommand = 1,  // the first character is none of the above
  kBadHex = 2,          // a non-hex character where a digit belongs (or dlc not 0-8)
  kIdOutOfRange = 3,    // standard id above 0x7FF or extended id above 0x1FFFFFFF
  kWrongLength = 4,     // the line is longer or shorter than its dlc says
};

const char* to_string(LineError error);

struct DecodedLine {
  LineKind kind = LineKind::kFrame;
  hal::CanFrame frame{};
  bool has_timestamp = false;  // the frame carried the adapter's timestamp (Z1)
  uint16_t timestamp_ms = 0;   // 0..59999, wraps each minute
  LineError error = LineError::kNone;

  constexpr bool ok() const { return error == LineError::kNone; }
};

// One line without its CR (a BEL is passed as the one-character line "\a").
DecodedLine decode_line(const char* line, size_t size);

// The S<n> command of a bit rate (S0 10 kbit/s .. S8 1 Mbit/s, the LAWICEL set); 0 when the
// rate has no code.
char bitrate_code(uint32_t bitrate);

// The channel commands, CR included: "C\r", "S<n>\r" (size 0 for a rate with no code), "O\r".
Line encode_close();
Line encode_bitrate(uint32_t bitrate);
Line encode_open();

}  // namespace twip::slcan
