#pragma once
// What a frame decoder returns: the value, or why the frame was not accepted. Decoders
// never read past dlc and never produce a non-finite value from a float field.

#include <cstdint>

#include "hal/can_frame.hpp"

namespace twip::protocol {

enum class DecodeError : uint8_t {
  kNone = 0,
  kWrongId = 1,       // identifier (or standard/extended format) is not the expected one
  kWrongLength = 2,   // dlc differs from the message's length
  kRemoteFrame = 3,   // a remote request where data was expected
  kNonFinite = 4,     // a float field is NaN or infinite
  kBadValue = 5,      // an enumerated field holds a value the protocol does not define, or reserved bits are set
  kBadChecksum = 6,   // the frame's checksum does not match its id and payload
  kOutOfRange = 7,    // a value lies outside the range the protocol allows
};

const char* to_string(DecodeError error);

// The checks of a fixed-length frame, in the decoding contract's order: id and standard
// format, not a remote frame, exact length.
DecodeError check_fixed_frame(const hal::CanFrame& f, uint32_t id, uint8_t dlc);

template <typename T>
struct Decoded {
  T value{};
  DecodeError error = DecodeError::kNone;

  constexpr bool ok() const { return error == DecodeError::kNone; }
};

template <typename T>
constexpr Decoded<T> decode_failure(DecodeError error) {
  return Decoded<T>{T{}, error};
}

}  // namespace twip::protocol
