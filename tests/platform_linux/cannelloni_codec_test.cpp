#include <doctest/doctest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "platform/linux/cannelloni_codec.hpp"

using namespace twip;
using namespace twip::platform;

namespace {
hal::CanFrame make(uint32_t id, bool extended, bool remote, std::vector<uint8_t> data, uint8_t dlc = 0xFF) {
  hal::CanFrame f;
  f.id = id;
  f.extended = extended;
  f.remote = remote;
  f.dlc = dlc == 0xFF ? static_cast<uint8_t>(data.size()) : dlc;
  for (size_t i = 0; i < data.size(); ++i) f.data[i] = data[i];
  return f;
}
}  // namespace

TEST_CASE("one torque frame encodes as the documented v2 DATA datagram") {
  // version 2, op DATA (0), seq 7, count 1 (big-endian), can_id 0x02E (big-endian), len 4, data
  const std::vector<uint8_t> expected = {0x02, 0x00, 0x07, 0x00, 0x01, 0x00, 0x00, 0x00, 0x2E,
                                         0x04, 0x00, 0x00, 0x20, 0x40};
  const hal::CanFrame f = make(0x02E, false, false, {0x00, 0x00, 0x20, 0x40});
  CHECK(encode_cannelloni(7, std::span(&f, 1)) == expected);
  const auto d = decode_cannelloni(expected);
  REQUIRE(d.ok());
  CHECK(d.packet.sequence == 7);
  REQUIRE(d.packet.frames.size() == 1);
  CHECK(d.packet.frames[0] == f);
}

TEST_CASE("extended ids carry the EFF flag and remote frames carry no data section") {
  const std::vector<uint8_t> datagram = {0x02, 0x00, 0xFF, 0x00, 0x02,
                                         0x92, 0x34, 0x56, 0x78, 0x02, 0xAB, 0xCD,  // EFF 0x12345678, 2 bytes
                                         0x40, 0x00, 0x00, 0x29, 0x08};             // RTR 0x029, len 8, no data
  const auto d = decode_cannelloni(datagram);
  REQUIRE(d.ok());
  CHECK(d.packet.sequence == 0xFF);
  REQUIRE(d.packet.frames.size() == 2);
  CHECK(d.packet.frames[0] == make(0x12345678, true, false, {0xAB, 0xCD}));
  CHECK(d.packet.frames[1] == make(0x029, false, true, {}, 8));
  CHECK(encode_cannelloni(0xFF, d.packet.frames) == datagram);
}

TEST_CASE("the frame count is big-endian") {
  std::vector<hal::CanFrame> frames(300, make(0x080, false, false, {1, 2, 3, 4}));
  const auto datagram = encode_cannelloni(0, frames);
  CHECK(datagram[3] == 0x01);
  CHECK(datagram[4] == 0x2C);
  const auto d = decode_cannelloni(datagram);
  REQUIRE(d.ok());
  CHECK(d.packet.frames.size() == 300);
}

TEST_CASE("an empty DATA packet is valid; CAN FD frames are skipped, not misread") {
  CHECK(decode_cannelloni(std::vector<uint8_t>{0x02, 0x00, 0x05, 0x00, 0x00}).ok());
  // GIVEN one CAN FD frame (len 12 | 0x80, a flags byte, 12 data bytes) then a classic one
  std::vector<uint8_t> d = {0x02, 0x00, 0x01, 0x00, 0x02, 0x00, 0x00, 0x01, 0x23, 0x8C, 0x00};
  for (int i = 0; i < 12; ++i) d.push_back(static_cast<uint8_t>(i));
  d.insert(d.end(), {0x00, 0x00, 0x00, 0x21, 0x01, 0x5A});
  const auto r = decode_cannelloni(d);
  REQUIRE(r.ok());
  CHECK(r.packet.skipped_frames == 1);
  REQUIRE(r.packet.frames.size() == 1);
  CHECK(r.packet.frames[0] == make(0x021, false, false, {0x5A}));
}

TEST_CASE("malformed datagrams are rejected whole, with the reason") {
  using E = CannelloniError;
  const auto err = [](std::vector<uint8_t> d) { return decode_cannelloni(d).error; };
  CHECK(err({0x02, 0x00, 0x00, 0x00}) == E::kTooShort);
  CHECK(err({0x01, 0x00, 0x00, 0x00, 0x00}) == E::kBadVersion);
  CHECK(err({0x02, 0x01, 0x00, 0x00, 0x00}) == E::kBadOpCode);  // ACK
  CHECK(err({0x02, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x21, 0x00}) == E::kTruncated);
  CHECK(err({0x02, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x21, 0x04, 0x01}) == E::kTruncated);
  CHECK(err({0x02, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x21, 0x09, 1, 2, 3, 4, 5, 6, 7, 8, 9}) ==
        E::kBadLength);
  CHECK(err({0x02, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x08, 0x00, 0x00}) == E::kBadId);
  CHECK(err({0x02, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x21, 0x00, 0xEE}) == E::kTrailingBytes);
  const std::string text = "hello, plant";
  CHECK(err(std::vector<uint8_t>(text.begin(), text.end())) == E::kBadVersion);
}

// Where upstream cannelloni's parser (mguentner/cannelloni parser.cpp, parseFrames) is
// looser, ours rejects the whole datagram: a lockstep tick must not run on part of what its
// sender meant, and a datagram that breaks the format is corruption or a sender bug.
TEST_CASE("stricter than upstream: bytes after the counted frames reject the datagram (upstream ignores them)") {
  // GIVEN one valid Estop frame (id 0x022, len 0) followed by two stray bytes
  const std::vector<uint8_t> d{0x02, 0x00, 0x07, 0x00, 0x01, 0x00, 0x00, 0x00, 0x22, 0x00, 0xAB, 0xCD};
  const auto r = decode_cannelloni(d);
  CHECK(r.error == CannelloniError::kTrailingBytes);
  CHECK(r.packet.frames.empty());  // upstream would have delivered the Estop
}

TEST_CASE("stricter than upstream: a classic frame longer than 8 bytes rejects the datagram (upstream copies it on)") {
  // GIVEN a non-FD frame whose len byte says 12 (upstream copies 12 bytes and hands the
  // frame to SocketCAN, whose write then fails)
  std::vector<uint8_t> d{0x02, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x2E, 0x0C};
  for (uint8_t i = 0; i < 12; ++i) d.push_back(i);
  const auto r = decode_cannelloni(d);
  CHECK(r.error == CannelloniError::kBadLength);
  CHECK(r.packet.frames.empty());
}

TEST_CASE("stricter than upstream: a bad frame mid-datagram rejects the frames before it too (upstream delivers them)") {
  // GIVEN a count of 3: a good torque frame, then a frame whose data runs past the end
  const std::vector<uint8_t> d{0x02, 0x00, 0x01, 0x00, 0x03,                    // header, 3 frames
                               0x00, 0x00, 0x00, 0x2E, 0x04, 0x00, 0x00, 0x20, 0x40,  // 0x02E, 4 bytes
                               0x00, 0x00, 0x00, 0x4E, 0x08, 0x00, 0x00};            // 0x04E, 8 promised, 2 there
  const auto r = decode_cannelloni(d);
  CHECK(r.error == CannelloniError::kTruncated);
  CHECK(r.packet.frames.empty());  // upstream would have delivered the 0x02E frame, then thrown
}

TEST_CASE("random frames survive a round trip and random bytes never crash the decoder") {
  std::mt19937 rng(42);
  std::vector<hal::CanFrame> frames;
  for (int i = 0; i < 200; ++i) {
    hal::CanFrame f;
    f.extended = rng() % 2 == 0;
    f.remote = rng() % 5 == 0;
    f.id = static_cast<uint32_t>(rng()) & (f.extended ? hal::kCanExtendedIdMask : hal::kCanStandardIdMask);
    f.dlc = static_cast<uint8_t>(rng() % 9);
    if (!f.remote) {
      for (uint8_t b = 0; b < f.dlc; ++b) f.data[b] = static_cast<uint8_t>(rng());
    }
    frames.push_back(f);
  }
  const auto d = decode_cannelloni(encode_cannelloni(3, frames));
  REQUIRE(d.ok());
  CHECK(d.packet.frames == frames);
  int accepted = 0;
  for (int i = 0; i < 2000; ++i) {
    std::vector<uint8_t> junk(rng() % 40);
    for (auto& b : junk) b = static_cast<uint8_t>(rng());
    if (i % 2 == 0 && junk.size() >= 2) junk[0] = 0x02, junk[1] = 0x00;  // get past the header checks
    accepted += decode_cannelloni(junk).ok() ? 1 : 0;
  }
  CHECK(accepted < 2000);
}
