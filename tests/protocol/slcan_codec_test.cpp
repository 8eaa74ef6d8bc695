#include <doctest/doctest.h>

#include <cstring>
#include <string>

#include "firmware/protocol/slcan_codec.hpp"

using namespace twip;
using namespace twip::slcan;

namespace {

hal::CanFrame make_frame(uint32_t id, bool extended, bool remote, std::initializer_list<uint8_t> data,
                         uint8_t dlc = 0xFF) {
  hal::CanFrame f;
  f.id = id;
  f.extended = extended;
  f.remote = remote;
  f.dlc = dlc == 0xFF ? static_cast<uint8_t>(data.size()) : dlc;
  size_t i = 0;
  for (uint8_t b : data) f.data[i++] = b;
  return f;
}

std::string encoded(const hal::CanFrame& f) {
  const Line line = encode_frame(f);
  return std::string(line.bytes.data(), line.size);
}

DecodedLine decode(const std::string& text) { return decode_line(text.data(), text.size()); }

}  // namespace

TEST_CASE("SLCAN encodes frames as the LAWICEL manual writes them") {
  GIVEN("frames of each kind") {
    THEN("standard data frames are t, 3 id digits, dlc, data in upper-case hex, CR") {
      CHECK(encoded(make_frame(0x123, false, false, {})) == "t1230\r");
      CHECK(encoded(make_frame(0x456, false, false, {0x11, 0x22, 0x33})) == "t4563112233\r");
      CHECK(encoded(make_frame(0x7FF, false, false, {0xAB, 0xCD, 0xEF, 0x01, 0x23, 0x45, 0x67, 0x89})) ==
            "t7FF8ABCDEF0123456789\r");
    }
    THEN("extended data frames are T with 8 id digits") {
      CHECK(encoded(make_frame(0x12ABCDEF, true, false, {0xA1, 0xB2})) == "T12ABCDEF2A1B2\r");
      CHECK(encoded(make_frame(0x1FFFFFFF, true, false, {})) == "T1FFFFFFF0\r");
    }
    THEN("remote frames are r / R with the requested length and no data") {
      CHECK(encoded(make_frame(0x123, false, true, {}, 8)) == "r1238\r");
      CHECK(encoded(make_frame(0x12345678, true, true, {}, 3)) == "R123456783\r");
    }
    THEN("the protocol's SYNC of tick 1 (id 0x080, uint32 LE) is one 14-byte line") {
      CHECK(encoded(make_frame(0x080, false, false, {0x01, 0x00, 0x00, 0x00})) == "t080401000000\r");
    }
  }
}

TEST_CASE("SLCAN refuses to encode a frame it cannot represent") {
  CHECK(encode_frame(make_frame(0x800, false, false, {})).size == 0);
  CHECK(encode_frame(make_frame(0x20000000, true, false, {})).size == 0);
  CHECK(encode_frame(make_frame(0x123, false, false, {}, 9)).size == 0);
}

TEST_CASE("SLCAN decodes lines back to the same frames") {
  GIVEN("every dlc in both formats, data and remote") {
    for (bool extended : {false, true}) {
      for (bool remote : {false, true}) {
        for (uint8_t dlc = 0; dlc <= 8; ++dlc) {
          hal::CanFrame f = make_frame(extended ? 0x1ABCDE12u : 0x5A5u, extended, remote, {}, dlc);
          if (!remote) {
            for (uint8_t i = 0; i < dlc; ++i) f.data[i] = static_cast<uint8_t>(0x11 * i + 0x0F);
          }
          const Line line = encode_frame(f);
          REQUIRE(line.size > 0);
          REQUIRE(line.bytes[line.size - 1] == '\r');
          const DecodedLine d = decode_line(line.bytes.data(), line.size - 1);
          THEN("the round trip is exact") {
            CHECK(d.ok());
            CHECK(d.kind == LineKind::kFrame);
            CHECK(d.frame == f);
          }
        }
      }
    }
  }
  THEN("lower-case hex is accepted") {
    const DecodedLine d = decode("t7ff2abcd");
    REQUIRE(d.ok());
    CHECK(d.frame == make_frame(0x7FF, false, false, {0xAB, 0xCD}));
  }
}

TEST_CASE("SLCAN decodes the adapter's replies") {
  CHECK(decode("").kind == LineKind::kAccepted);
  CHECK(decode("z").kind == LineKind::kQueued);
  CHECK(decode("Z").kind == LineKind::kQueued);
  const DecodedLine bel = decode("\a");
  CHECK(bel.ok());
  CHECK(bel.kind == LineKind::kError);
}

TEST_CASE("SLCAN rejects malformed lines with an error code") {
  CHECK(decode("x1230").error == LineError::kUnknownCommand);
  CHECK(decode("t12").error == LineError::kWrongLength);
  CHECK(decode("T1234567").error == LineError::kWrongLength);
  CHECK(decode("t12G0").error == LineError::kBadHex);
  CHECK(decode("t1239").error == LineError::kBadHex);                     // dlc 9
  CHECK(decode("t1232112G").error == LineError::kBadHex);                // bad data digit
  CHECK(decode("t8000").error == LineError::kIdOutOfRange);              // 0x800 > 0x7FF
  CHECK(decode("T200000000").error == LineError::kIdOutOfRange);         // > 0x1FFFFFFF
  CHECK(decode("t123211").error == LineError::kWrongLength);             // dlc 2, one byte
  CHECK(decode("t12321122FF").error == LineError::kWrongLength);         // dlc 2, three bytes
  CHECK(decode("r12380").error == LineError::kWrongLength);              // remote with data
  CHECK(decode("zz").error == LineError::kWrongLength);
  CHECK(std::strcmp(to_string(LineError::kBadHex), "bad hex digit") == 0);
}

TEST_CASE("SLCAN decodes frames with the 4-digit timestamp an adapter adds after Z1") {
  const auto std_frame = decode("t02E40000204003E8");
  REQUIRE(std_frame.ok());
  CHECK(std_frame.frame.id == 0x02E);
  CHECK(std_frame.frame.dlc == 4);
  CHECK(std_frame.frame.data[3] == 0x40);
  CHECK(std_frame.has_timestamp);
  CHECK(std_frame.timestamp_ms == 1000);
  const auto ext = decode("T1FFFFFFF8AABBCCDDEEFF0011EA5F");
  REQUIRE(ext.ok());
  CHECK(ext.frame.extended);
  CHECK(ext.frame.data[7] == 0x11);
  CHECK(ext.timestamp_ms == 59999);
  const auto rtr = decode("r02980123");
  REQUIRE(rtr.ok());
  CHECK(rtr.frame.remote);
  CHECK(rtr.frame.dlc == 8);
  CHECK(rtr.timestamp_ms == 0x123);
  CHECK_FALSE(decode("t02E400002040").has_timestamp);
  // a timestamp is 4 hex digits below 60000 ms; other lengths stay wrong
  CHECK(decode("t02E400002040EA60").error == LineError::kBadHex);
  CHECK(decode("t02E400002040G000").error == LineError::kBadHex);
  CHECK(decode("t02E40000204003E").error == LineError::kWrongLength);
}

TEST_CASE("SLCAN skips the status lines adapters send: version, serial number, status flags") {
  for (const char* line : {"V1013", "v0100", "NA123", "F00"}) {
    CAPTURE(line);
    const auto d = decode(line);
    REQUIRE(d.ok());
    CHECK(d.kind == LineKind::kStatus);
  }
}

TEST_CASE("SLCAN channel commands are the LAWICEL ones Linux's slcan sends: C, S<n>, O") {
  const auto text = [](const Line& l) { return std::string(l.bytes.data(), l.size); };
  CHECK(text(encode_close()) == "C\r");
  CHECK(text(encode_open()) == "O\r");
  CHECK(text(encode_bitrate(1000000)) == "S8\r");
  CHECK(text(encode_bitrate(500000)) == "S6\r");
  CHECK(text(encode_bitrate(10000)) == "S0\r");
  CHECK(encode_bitrate(333333).size == 0);
}
