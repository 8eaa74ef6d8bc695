#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "firmware/protocol/can_id_map.hpp"
#include "firmware/protocol/param_frames.hpp"
#include "tests/protocol/frame_bytes.hpp"

using namespace twip;
using namespace twip::protocol;
using twip::hal::CanFrame;
using twip::test::frame;
using twip::test::hex;

TEST_CASE("GIVEN a set request WHEN encoded THEN op, seq, index LE and the float's bits LE at 0x130") {
  // 31.5f = 0x41FC0000
  const CanFrame f = encode_param_request(ParamRequest{ParamOp::kSet, 0x2A, 0x0102, 31.5f});
  CHECK(f == frame(0x130, {0x03, 0x2A, 0x02, 0x01, 0x00, 0x00, 0xFC, 0x41}));
  const auto d = decode_param_request(f);
  REQUIRE(d.ok());
  CHECK(d.value.op == ParamOp::kSet);
  CHECK(d.value.seq == 0x2A);
  CHECK(d.value.index == 0x0102);
  CHECK(d.value.value == 31.5f);
}

TEST_CASE("GIVEN each op without a field WHEN encoded THEN index and value are zero bytes") {
  CHECK(encode_param_request({ParamOp::kInfo, 1, 0, 0.0f}) == frame(0x130, {0x01, 0x01, 0, 0, 0, 0, 0, 0}));
  CHECK(encode_param_request({ParamOp::kGet, 2, 9, 0.0f}) == frame(0x130, {0x02, 0x02, 0x09, 0, 0, 0, 0, 0}));
  CHECK(encode_param_request({ParamOp::kCommit, 3, 0, 0.0f}) == frame(0x130, {0x04, 0x03, 0, 0, 0, 0, 0, 0}));
  CHECK(encode_param_request({ParamOp::kSave, 4, 0, 0.0f}) == frame(0x130, {0x05, 0x04, 0, 0, 0, 0, 0, 0}));
  CHECK(encode_param_request({ParamOp::kReset, 5, 0, 0.0f}) == frame(0x130, {0x06, 0x05, 0, 0, 0, 0, 0, 0}));
}

TEST_CASE("GIVEN a refusal WHEN encoded THEN the reason is the op byte's high nibble at 0x131") {
  // -1.0f = 0xBF800000
  const CanFrame f = encode_param_response({ParamOp::kSet, ParamReason::kOutOfRange, 0xFE, 0x0011, -1.0f});
  CHECK(f == frame(0x131, {0x33, 0xFE, 0x11, 0x00, 0x00, 0x00, 0x80, 0xBF}));
  const auto d = decode_param_response(f);
  REQUIRE(d.ok());
  CHECK(d.value.op == ParamOp::kSet);
  CHECK(d.value.reason == ParamReason::kOutOfRange);
  CHECK(d.value.seq == 0xFE);
  CHECK(d.value.index == 0x11);
  CHECK(d.value.value == -1.0f);
  // AND the info answer: the field count and the schema (a whole number) as the value
  CHECK(hex(encode_param_response({ParamOp::kInfo, ParamReason::kOk, 0, 43, 4660.0f})) == "01 00 2B 00 00 A0 91 45");
  CHECK(hex(encode_param_response({ParamOp::kCommit, ParamReason::kBadOp, 1, kNoField, 0.0f})) ==
        "94 01 FF FF 00 00 00 00");
}

TEST_CASE("GIVEN malformed requests WHEN decoded THEN each is refused with its error, seq kept when answerable") {
  CHECK(decode_param_request(frame(0x131, {3, 0, 0, 0, 0, 0, 0, 0})).error == DecodeError::kWrongId);
  CHECK(decode_param_request(frame(0x130, {3, 0, 0, 0, 0, 0, 0})).error == DecodeError::kWrongLength);
  CanFrame remote = frame(0x130, {3, 0, 0, 0, 0, 0, 0, 0});
  remote.remote = true;
  CHECK(decode_param_request(remote).error == DecodeError::kRemoteFrame);
  CanFrame ext = frame(0x130, {3, 0, 0, 0, 0, 0, 0, 0});
  ext.extended = true;
  CHECK(decode_param_request(ext).error == DecodeError::kWrongId);
  // an unknown op: answerable (seq kept)
  auto d = decode_param_request(frame(0x130, {0x07, 0x55, 0, 0, 0, 0, 0, 0}));
  CHECK(d.error == DecodeError::kBadValue);
  CHECK(d.value.seq == 0x55);
  CHECK(decode_param_request(frame(0x130, {0x00, 0x55, 0, 0, 0, 0, 0, 0})).error == DecodeError::kBadValue);
  CHECK(decode_param_request(frame(0x130, {0x12, 0x55, 0, 0, 0, 0, 0, 0})).error == DecodeError::kBadValue);
  // a get with a value, a save with an index: reserved bytes not zero
  d = decode_param_request(frame(0x130, {0x02, 0x56, 0x01, 0, 0, 0, 0x80, 0x3F}));
  CHECK(d.error == DecodeError::kBadValue);
  CHECK(d.value.op == ParamOp::kGet);
  CHECK(d.value.seq == 0x56);
  CHECK(decode_param_request(frame(0x130, {0x05, 0x57, 0x01, 0, 0, 0, 0, 0})).error == DecodeError::kBadValue);
  // a set of NaN (0x7FC00000) and of +inf (0x7F800000)
  d = decode_param_request(frame(0x130, {0x03, 0x58, 0x04, 0, 0, 0, 0xC0, 0x7F}));
  CHECK(d.error == DecodeError::kNonFinite);
  CHECK(d.value.op == ParamOp::kSet);
  CHECK(d.value.seq == 0x58);
  CHECK(d.value.index == 4);
  CHECK(decode_param_request(frame(0x130, {0x03, 0x58, 0x04, 0, 0, 0, 0x80, 0x7F})).error == DecodeError::kNonFinite);
}

TEST_CASE("GIVEN malformed responses WHEN decoded THEN refused") {
  CHECK(decode_param_response(frame(0x131, {0x00, 0, 0, 0, 0, 0, 0, 0})).error == DecodeError::kBadValue);  // op 0
  CHECK(decode_param_response(frame(0x131, {0xA1, 0, 0, 0, 0, 0, 0, 0})).error == DecodeError::kBadValue);  // reason 10
  CHECK(decode_param_response(frame(0x131, {0x02, 0, 0, 0, 0, 0, 0xC0, 0x7F})).error == DecodeError::kNonFinite);
  CHECK(decode_param_response(frame(0x130, {0x02, 0, 0, 0, 0, 0, 0, 0})).error == DecodeError::kWrongId);
}

TEST_CASE("GIVEN any 8 bytes at 0x130 WHEN a request decodes THEN encoding it gives the same bytes and decodes equal") {
  std::mt19937 rng(13);
  int accepted = 0;
  for (int i = 0; i < 200000; ++i) {
    CanFrame f;
    f.id = kParamRequestId;
    f.dlc = 8;
    // bias toward valid ops and zero reserved bytes so every op is reached
    for (auto& b : f.data) b = static_cast<uint8_t>(rng());
    f.data[0] = static_cast<uint8_t>(rng() % 8);
    if (rng() % 2) f.data[2] = f.data[3] = 0;
    if (rng() % 2) f.data[4] = f.data[5] = f.data[6] = f.data[7] = 0;
    const auto d = decode_param_request(f);
    if (!d.ok()) continue;
    ++accepted;
    const CanFrame again = encode_param_request(d.value);
    REQUIRE(again == f);
    const auto d2 = decode_param_request(again);
    REQUIRE(d2.ok());
    CHECK(d2.value.op == d.value.op);
    CHECK(d2.value.seq == d.value.seq);
    CHECK(d2.value.index == d.value.index);
    CHECK(std::bit_cast<uint32_t>(d2.value.value) == std::bit_cast<uint32_t>(d.value.value));
  }
  CHECK(accepted > 10000);
}

TEST_CASE("GIVEN any response WHEN encoded and decoded THEN it round-trips") {
  std::mt19937 rng(31);
  for (int i = 0; i < 20000; ++i) {
    ParamResponse r;
    r.op = static_cast<ParamOp>(1 + rng() % kMaxParamOp);
    r.reason = static_cast<ParamReason>(rng() % (kMaxParamReason + 1));
    r.seq = static_cast<uint8_t>(rng());
    r.index = static_cast<uint16_t>(rng());
    r.value = std::ldexp(static_cast<float>(static_cast<int32_t>(rng())), static_cast<int>(rng() % 40) - 40);
    const auto d = decode_param_response(encode_param_response(r));
    REQUIRE(d.ok());
    CHECK(d.value.op == r.op);
    CHECK(d.value.reason == r.reason);
    CHECK(d.value.seq == r.seq);
    CHECK(d.value.index == r.index);
    CHECK(d.value.value == r.value);
    CHECK(encode_param_response(d.value) == encode_param_response(r));
  }
}

TEST_CASE("every op and reason has its own text") {
  for (uint8_t op = 1; op <= kMaxParamOp; ++op)
    CHECK(std::string(to_string(static_cast<ParamOp>(op))) != "unknown op");
  for (uint8_t r = 0; r <= kMaxParamReason; ++r)
    CHECK(std::string(to_string(static_cast<ParamReason>(r))) != "unknown reason");
}
