#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "firmware/protocol/can_id_map.hpp"
#include "firmware/protocol/crc8_sae_j1850.hpp"
#include "firmware/protocol/drive_command.hpp"
#include "tests/protocol/frame_bytes.hpp"

using namespace twip;
using namespace twip::protocol;
using twip::hal::CanFrame;
using twip::test::frame;
using twip::test::hex;

// The expected bytes below were written from the spec (SPEC-drive.md) and their checksums
// computed with an independent bitwise CRC-8/SAE-J1850 in Python, not with this code.

namespace {

CanFrame with_fixed_crc(CanFrame f) {
  Crc8SaeJ1850 crc;
  crc.add(static_cast<uint8_t>(f.id));
  crc.add(static_cast<uint8_t>(f.id >> 8));
  crc.add(f.data.data(), 7);
  f.data[7] = crc.value();
  return f;
}

}  // namespace

TEST_CASE("CRC-8/SAE-J1850 gives the catalogue check value 0x4B over \"123456789\"") {
  Crc8SaeJ1850 crc;
  const char* digits = "123456789";
  crc.add(reinterpret_cast<const uint8_t*>(digits), std::strlen(digits));
  CHECK(crc.value() == 0x4B);
  // AND no byte at all leaves init ^ xorout
  CHECK(Crc8SaeJ1850{}.value() == 0x00);
}

TEST_CASE("the drive command id sits above SYNC and below the IMU and telemetry") {
  CHECK(kDriveCommandId == 0x090);
  CHECK(kDriveCommandId > kSyncId);
  CHECK(kDriveCommandId < kImuGyroId);
  CHECK(kDriveCommandId < kTelemetryStateId);
}

TEST_CASE("drive command frames match hand-built bytes") {
  // GIVEN rest with no request and counter 0
  CHECK(encode_drive_command(DriveCommand{}) == frame(0x090, {0, 0, 0, 0, 0, 0, 0, 0x92}));
  // GIVEN 0.5 m/s (500 LSB), -0.25 rad/s (-250 LSB), arm, counter 3
  CHECK(hex(encode_drive_command(DriveCommand{0.5f, -0.25f, OperatorRequest::kArm, 3})) ==
        "F4 01 06 FF 01 03 00 88");
  // GIVEN the limits: -2 m/s, +3 rad/s, e-stop, counter 15
  CHECK(hex(encode_drive_command(DriveCommand{-2.0f, 3.0f, OperatorRequest::kEstop, 15})) ==
        "30 F8 B8 0B 03 0F 00 F0");
  const CanFrame f = encode_drive_command(DriveCommand{});
  CHECK(f.id == kDriveCommandId);
  CHECK_FALSE(f.extended);
  CHECK_FALSE(f.remote);
  CHECK(f.dlc == 8);
}

TEST_CASE("decoding the hand-built frames gives the values back") {
  const auto d = decode_drive_command(frame(0x090, {0xF4, 0x01, 0x06, 0xFF, 0x01, 0x03, 0x00, 0x88}));
  REQUIRE(d.ok());
  CHECK(d.value.speed_mps == doctest::Approx(0.5f).epsilon(1e-6));
  CHECK(d.value.yaw_rate_radps == doctest::Approx(-0.25f).epsilon(1e-6));
  CHECK(d.value.request == OperatorRequest::kArm);
  CHECK(d.value.counter == 3);

  const auto e = decode_drive_command(frame(0x090, {0x30, 0xF8, 0xB8, 0x0B, 0x03, 0x0F, 0x00, 0xF0}));
  REQUIRE(e.ok());
  CHECK(e.value.speed_mps == doctest::Approx(-2.0f).epsilon(1e-6));
  CHECK(e.value.yaw_rate_radps == doctest::Approx(3.0f).epsilon(1e-6));
  CHECK(e.value.request == OperatorRequest::kEstop);
  CHECK(e.value.counter == 15);
}

TEST_CASE("values are rounded to the nearest LSB and the counter taken mod 16") {
  // 1.2345 m/s is 1234.5 LSB: rounds away from zero to 1235 = 0x04D3
  CHECK(hex(encode_drive_command(DriveCommand{1.2345f, 0.0f, OperatorRequest::kNone, 0})) ==
        "D3 04 00 00 00 00 00 B6");
  const auto counts = [](float speed, float yaw) {
    const CanFrame f = encode_drive_command(DriveCommand{speed, yaw, OperatorRequest::kNone, 0});
    return std::pair<int, int>{static_cast<int16_t>(f.data[0] | f.data[1] << 8),
                               static_cast<int16_t>(f.data[2] | f.data[3] << 8)};
  };
  CHECK(counts(0.0004f, -0.0004f) == std::pair<int, int>{0, 0});
  CHECK(counts(0.0006f, -0.0006f) == std::pair<int, int>{1, -1});
  CHECK(counts(-0.3337f, 2.9996f) == std::pair<int, int>{-334, 3000});
  // the counter: 17 mod 16 = 1, and the upper nibble stays clear
  CHECK(encode_drive_command(DriveCommand{0, 0, OperatorRequest::kNone, 17}).data[5] == 1);
}

TEST_CASE("encode then decode is the identity to half an LSB for every in-range value") {
  for (int i = -2000; i <= 2000; i += 7) {
    for (int req = 0; req <= 4; ++req) {
      DriveCommand c;
      c.speed_mps = static_cast<float>(i) * 1e-3f + 0.0003f;
      c.yaw_rate_radps = static_cast<float>(-i) * 1.5e-3f;
      c.request = static_cast<OperatorRequest>(req);
      c.counter = static_cast<uint8_t>((i + 2000) % 16);
      const auto d = decode_drive_command(encode_drive_command(c));
      REQUIRE(d.ok());
      CHECK(std::fabs(d.value.speed_mps - c.speed_mps) <= 0.5e-3f + 1e-6f);
      CHECK(std::fabs(d.value.yaw_rate_radps - c.yaw_rate_radps) <= 0.5e-3f + 1e-6f);
      CHECK(d.value.request == c.request);
      CHECK(d.value.counter == c.counter);
    }
  }
}

TEST_CASE("every rejection reason, in the decoding contract's order") {
  const CanFrame good = encode_drive_command(DriveCommand{0.5f, -0.25f, OperatorRequest::kArm, 3});
  REQUIRE(decode_drive_command(good).ok());

  SUBCASE("wrong id: the frame copied to another id") {
    CanFrame f = good;
    f.id = 0x091;
    CHECK(decode_drive_command(f).error == DecodeError::kWrongId);
  }
  SUBCASE("extended format with the same id number") {
    CanFrame f = good;
    f.extended = true;
    CHECK(decode_drive_command(f).error == DecodeError::kWrongId);
  }
  SUBCASE("remote frame") {
    CanFrame f = good;
    f.remote = true;
    CHECK(decode_drive_command(f).error == DecodeError::kRemoteFrame);
  }
  SUBCASE("dlc 7 and 0") {
    CanFrame f = good;
    f.dlc = 7;
    CHECK(decode_drive_command(f).error == DecodeError::kWrongLength);
    f.dlc = 0;
    CHECK(decode_drive_command(f).error == DecodeError::kWrongLength);
  }
  SUBCASE("a single flipped bit in any payload byte fails the checksum") {
    for (size_t byte = 0; byte < 8; ++byte) {
      for (int bit = 0; bit < 8; ++bit) {
        CanFrame f = good;
        f.data[byte] ^= static_cast<uint8_t>(1u << bit);
        CAPTURE(byte);
        CAPTURE(bit);
        CHECK(decode_drive_command(f).error == DecodeError::kBadChecksum);
      }
    }
  }
  SUBCASE("a frame whose checksum was computed for another id fails at 0x090") {
    // 00.. with the CRC of id 0x091 (0xF7, from the Python reference) instead of 0x92
    CHECK(decode_drive_command(frame(0x090, {0, 0, 0, 0, 0, 0, 0, 0xF7})).error == DecodeError::kBadChecksum);
  }
  SUBCASE("reserved bits and undefined requests are bad values even with a valid checksum") {
    CanFrame f = good;
    f.data[5] = 0x13;  // counter 3 with bit 4 set
    CHECK(decode_drive_command(with_fixed_crc(f)).error == DecodeError::kBadValue);
    f = good;
    f.data[6] = 0x01;
    CHECK(decode_drive_command(with_fixed_crc(f)).error == DecodeError::kBadValue);
    f = good;
    f.data[4] = 5;
    CHECK(decode_drive_command(with_fixed_crc(f)).error == DecodeError::kBadValue);
    f.data[4] = 0xFF;
    CHECK(decode_drive_command(with_fixed_crc(f)).error == DecodeError::kBadValue);
  }
  SUBCASE("one LSB past either limit is out of range; the limits themselves are accepted") {
    CHECK(decode_drive_command(encode_drive_command(DriveCommand{2.0f, -3.0f, OperatorRequest::kNone, 0})).ok());
    CHECK(decode_drive_command(encode_drive_command(DriveCommand{-2.0f, 3.0f, OperatorRequest::kNone, 0})).ok());
    CHECK(decode_drive_command(encode_drive_command(DriveCommand{2.001f, 0, OperatorRequest::kNone, 0})).error ==
          DecodeError::kOutOfRange);
    CHECK(decode_drive_command(encode_drive_command(DriveCommand{-2.001f, 0, OperatorRequest::kNone, 0})).error ==
          DecodeError::kOutOfRange);
    CHECK(decode_drive_command(encode_drive_command(DriveCommand{0, 3.001f, OperatorRequest::kNone, 0})).error ==
          DecodeError::kOutOfRange);
    CHECK(decode_drive_command(encode_drive_command(DriveCommand{0, -3.001f, OperatorRequest::kNone, 0})).error ==
          DecodeError::kOutOfRange);
    // hand-built: 2001 LSB = 0x07D1 with its CRC
    CHECK(decode_drive_command(with_fixed_crc(frame(0x090, {0xD1, 0x07, 0, 0, 0, 0, 0, 0}))).error ==
          DecodeError::kOutOfRange);
  }
  SUBCASE("NaN, infinities and huge values encode to frames the receiver rejects, never to a clipped target") {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    for (float v : {nan, inf, -inf, 1e9f, -1e9f, 40.0f}) {
      CAPTURE(v);
      CHECK(decode_drive_command(encode_drive_command(DriveCommand{v, 0, OperatorRequest::kNone, 0})).error ==
            DecodeError::kOutOfRange);
      CHECK(decode_drive_command(encode_drive_command(DriveCommand{0, v, OperatorRequest::kNone, 0})).error ==
            DecodeError::kOutOfRange);
    }
  }
}

TEST_CASE("the new decode errors and the requests have names") {
  CHECK(std::string(to_string(DecodeError::kBadChecksum)) == "bad checksum");
  CHECK(std::string(to_string(DecodeError::kOutOfRange)) == "value out of range");
  CHECK(std::string(to_string(OperatorRequest::kEstop)) == "estop");
  CHECK(std::string(to_string(OperatorRequest::kArm)) == "arm");
}
