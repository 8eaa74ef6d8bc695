// The parameter server: the firmware's end of the CAN parameter protocol, against a fake
// flash. STANDBY only; a set is staged and the whole checked at commit; a refusal changes
// nothing; save and boot through the two-copy store.
#include <doctest/doctest.h>

#include <bit>
#include <string>

#include "firmware/config/param_server.hpp"
#include "firmware/config/param_table.hpp"
#include "firmware/protocol/can_id_map.hpp"
#include "tests/config/fake_flash.hpp"

using twip::config::FirmwareConfig;
using twip::config::ParamServer;
using twip::config::StoreSource;
using twip::protocol::ParamOp;
using twip::protocol::ParamReason;
using twip::protocol::ParamRequest;
using twip::protocol::ParamResponse;
using twip::test::FakeFlash;

namespace {

constexpr uint32_t kSectorWords = 256;

uint16_t index_of(const char* name) {
  const int i = twip::config::field_index(name);
  REQUIRE(i >= 0);
  return static_cast<uint16_t>(i);
}

ParamResponse ask(ParamServer& s, ParamOp op, const char* name = nullptr, float value = 0.0f, bool standby = true) {
  static uint8_t seq = 0;
  ParamRequest q{op, ++seq, name ? index_of(name) : uint16_t{0}, value};
  const ParamResponse r = s.answer(q, standby);
  CHECK(r.seq == q.seq);
  CHECK(r.op == q.op);
  return r;
}

float get(ParamServer& s, const char* name) {
  const ParamResponse r = ask(s, ParamOp::kGet, name);
  REQUIRE(r.reason == ParamReason::kOk);
  return r.value;
}

// set + commit, as twip-param's `set` does
ParamReason set(ParamServer& s, const char* name, float value, bool standby = true) {
  const ParamResponse r = ask(s, ParamOp::kSet, name, value, standby);
  if (r.reason != ParamReason::kOk) return r.reason;
  return ask(s, ParamOp::kCommit, nullptr, 0.0f, standby).reason;
}

}  // namespace

TEST_CASE("GIVEN an empty store WHEN the server boots THEN it runs the defaults and says so") {
  FakeFlash flash(2, kSectorWords);
  FirmwareConfig defaults;
  defaults.robot.m_b = 30.0f;
  ParamServer s(flash, defaults);
  CHECK(s.boot() == StoreSource::kDefaults);
  CHECK(s.source() == StoreSource::kDefaults);
  CHECK_FALSE(s.stored_rejected());
  CHECK(get(s, "robot.m_b") == 30.0f);
  CHECK_FALSE(s.unapplied());
  // AND info names the table: its field count and schema
  const ParamResponse info = ask(s, ParamOp::kInfo);
  CHECK(info.reason == ParamReason::kOk);
  CHECK(info.index == twip::config::param_fields().size());
  CHECK(info.value == static_cast<float>(twip::config::table_schema()));
  CHECK(twip::config::param_fields().size() <= ParamServer::kMaxFields);
}

TEST_CASE("GIVEN STANDBY WHEN a value is set, committed and saved THEN the next boot runs it from the sector written") {
  FakeFlash flash(2, kSectorWords);
  {
    ParamServer s(flash, FirmwareConfig{});
    s.boot();
    CHECK(set(s, "supervisor.tilt_limit", 0.7f) == ParamReason::kOk);
    CHECK(get(s, "supervisor.tilt_limit") == 0.7f);
    // THEN it is a new revision, unapplied until the app says it runs it
    CHECK(s.booted().tilt_limit_rad == 0.8f);
    CHECK(s.unapplied());
    s.applied(s.revision());
    CHECK_FALSE(s.unapplied());
    CHECK(ask(s, ParamOp::kSave).reason == ParamReason::kOk);
  }
  ParamServer again(flash, FirmwareConfig{});
  CHECK(again.boot() == StoreSource::kSectorA);
  CHECK(again.booted().tilt_limit_rad == 0.7f);
  CHECK(get(again, "supervisor.tilt_limit") == 0.7f);
  CHECK_FALSE(again.unapplied());
  // AND a second save goes to the other sector, the newer copy
  CHECK(set(again, "supervisor.tilt_limit", 0.6f) == ParamReason::kOk);
  CHECK(ask(again, ParamOp::kSave).reason == ParamReason::kOk);
  ParamServer third(flash, FirmwareConfig{});
  CHECK(third.boot() == StoreSource::kSectorB);
  CHECK(third.booted().tilt_limit_rad == 0.6f);
}

TEST_CASE("GIVEN a loop not in STANDBY WHEN set, commit, save or reset arrive THEN each is refused and nothing changes") {
  FakeFlash flash(2, kSectorWords);
  ParamServer s(flash, FirmwareConfig{});
  s.boot();
  const ParamResponse r = ask(s, ParamOp::kSet, "motor.torque_limit", 10.0f, false);
  CHECK(r.reason == ParamReason::kNotInStandby);
  CHECK(r.value == 19.0f);  // the running value, unchanged
  CHECK(ask(s, ParamOp::kCommit, nullptr, 0.0f, false).reason == ParamReason::kNotInStandby);
  CHECK(ask(s, ParamOp::kSave, nullptr, 0.0f, false).reason == ParamReason::kNotInStandby);
  CHECK(ask(s, ParamOp::kReset, nullptr, 0.0f, false).reason == ParamReason::kNotInStandby);
  CHECK(flash.operations() == 0);  // the store was not touched
  CHECK_FALSE(s.staged());
  // AND reading works in any mode
  CHECK(ask(s, ParamOp::kGet, "motor.torque_limit", 0.0f, false).value == 19.0f);
  CHECK(ask(s, ParamOp::kInfo, nullptr, 0.0f, false).reason == ParamReason::kOk);
  CHECK(s.counters().refused == 4);
}

TEST_CASE("GIVEN a value a field's own check refuses WHEN set THEN its reason is answered and nothing is staged") {
  FakeFlash flash(2, kSectorWords);
  ParamServer s(flash, FirmwareConfig{});
  s.boot();
  CHECK(ask(s, ParamOp::kSet, "robot.m_b", 5000.0f).reason == ParamReason::kOutOfRange);
  CHECK(ask(s, ParamOp::kSet, "motor.left.node_id", 1.5f).reason == ParamReason::kNotInteger);
  CHECK(ask(s, ParamOp::kSet, "motor.left.direction", 0.0f).reason == ParamReason::kNotASign);
  CHECK(ask(s, ParamOp::kSet, "controller.kind", 7.0f).reason == ParamReason::kOutOfRange);
  CHECK_FALSE(s.staged());
  // AND a refused set drops what was staged before it: a batch never commits in part
  REQUIRE(ask(s, ParamOp::kSet, "motor.torque_limit", 10.0f).reason == ParamReason::kOk);
  CHECK(s.staged());
  CHECK(ask(s, ParamOp::kSet, "robot.m_b", -1.0f).reason == ParamReason::kOutOfRange);
  CHECK_FALSE(s.staged());
  CHECK(ask(s, ParamOp::kCommit).reason == ParamReason::kOk);
  CHECK(s.running().torque_limit_nm == 19.0f);
  // AND info (a new session) drops fields a host staged and never committed
  REQUIRE(ask(s, ParamOp::kSet, "motor.torque_limit", 10.0f).reason == ParamReason::kOk);
  CHECK(ask(s, ParamOp::kInfo).reason == ParamReason::kOk);
  CHECK_FALSE(s.staged());
  const ParamResponse unknown = s.answer(ParamRequest{ParamOp::kGet, 9, 999, 0.0f}, true);
  CHECK(unknown.reason == ParamReason::kUnknownIndex);
  CHECK(s.answer(ParamRequest{ParamOp::kSet, 9, 999, 1.0f}, true).reason == ParamReason::kUnknownIndex);
  CHECK(ParamServer::same(s.running(), FirmwareConfig{}));
}

TEST_CASE("GIVEN staged fields WHEN the whole does not hold together THEN commit names the field and running stays") {
  FakeFlash flash(2, kSectorWords);
  ParamServer s(flash, FirmwareConfig{});
  s.boot();
  const uint32_t revision = s.revision();
  // a surface singular near upright for this robot (firmware_config_test): each field in range
  REQUIRE(ask(s, ParamOp::kSet, "gains.c2", 1.0f).reason == ParamReason::kOk);
  CHECK(s.staged());
  CHECK(get(s, "gains.c2") != 1.0f);  // staged, not running
  const ParamResponse r = ask(s, ParamOp::kCommit);
  CHECK(r.reason == ParamReason::kConfigInvalid);
  CHECK(r.index == index_of("gains.c2"));
  CHECK(r.value == FirmwareConfig{}.gains.surface.c2);  // the running value
  CHECK(ParamServer::same(s.running(), FirmwareConfig{}));
  CHECK(s.revision() == revision);  // nothing for the app to apply
  CHECK_FALSE(s.unapplied());
  // AND the refused fields are dropped: the next commit has nothing of them
  CHECK_FALSE(s.staged());
  CHECK(set(s, "motor.torque_limit", 12.0f) == ParamReason::kOk);
  CHECK(s.running().gains.surface.c2 == FirmwareConfig{}.gains.surface.c2);
  CHECK(s.running().torque_limit_nm == 12.0f);
  // AND an LQR set that does not stabilise is named as no single field
  REQUIRE(ask(s, ParamOp::kSet, "gains.lqr_k1", -10.0f).reason == ParamReason::kOk);
  REQUIRE(ask(s, ParamOp::kSet, "gains.lqr_k2", 0.0f).reason == ParamReason::kOk);
  REQUIRE(ask(s, ParamOp::kSet, "gains.lqr_k3", 0.0f).reason == ParamReason::kOk);
  REQUIRE(ask(s, ParamOp::kSet, "gains.lqr_k4", 0.0f).reason == ParamReason::kOk);
  const ParamResponse lqr = ask(s, ParamOp::kCommit);
  CHECK(lqr.reason == ParamReason::kConfigInvalid);
  CHECK(lqr.index == twip::protocol::kNoField);
  CHECK(lqr.value == 0.0f);
  CHECK(s.running().gains.lqr == FirmwareConfig{}.gains.lqr);
}

TEST_CASE("GIVEN two fields that only hold together WHEN staged one by one and committed once THEN both run") {
  FakeFlash flash(2, kSectorWords);
  ParamServer s(flash, FirmwareConfig{});
  s.boot();
  // each wheel alone with another gear ratio would count differently from the other one
  CHECK(set(s, "motor.left.gear_ratio", 2.0f) == ParamReason::kConfigInvalid);
  REQUIRE(ask(s, ParamOp::kSet, "motor.left.gear_ratio", 2.0f).reason == ParamReason::kOk);
  REQUIRE(ask(s, ParamOp::kSet, "motor.right.gear_ratio", 2.0f).reason == ParamReason::kOk);
  CHECK(ask(s, ParamOp::kCommit).reason == ParamReason::kOk);
  CHECK(get(s, "motor.left.gear_ratio") == 2.0f);
  CHECK(get(s, "motor.right.gear_ratio") == 2.0f);
}

TEST_CASE("GIVEN a changed running set WHEN reset THEN the defaults run again; the store keeps what was saved") {
  FakeFlash flash(2, kSectorWords);
  FirmwareConfig defaults;
  defaults.imu_height_m = 0.1f;
  ParamServer s(flash, defaults);
  s.boot();
  REQUIRE(set(s, "imu.height", 0.2f) == ParamReason::kOk);
  REQUIRE(ask(s, ParamOp::kSave).reason == ParamReason::kOk);
  const uint32_t revision = s.revision();
  CHECK(ask(s, ParamOp::kReset).reason == ParamReason::kOk);
  CHECK(get(s, "imu.height") == 0.1f);
  CHECK(s.revision() == revision + 1);
  ParamServer after(flash, defaults);
  after.boot();
  CHECK(after.booted().imu_height_m == 0.2f);
}

TEST_CASE("GIVEN a stored copy that no longer passes validate() WHEN booted THEN the defaults run and it is flagged") {
  FakeFlash flash(2, kSectorWords);
  twip::config::ParamStore store(flash, twip::config::ParamStore::Params{0, 1, twip::config::table_schema()});
  FirmwareConfig bad;
  bad.motor[1].node_id = bad.motor[0].node_id;  // each field in range, the whole refused
  uint32_t words[ParamServer::kMaxFields];
  const uint32_t n = ParamServer::to_words(bad, words, ParamServer::kMaxFields);
  REQUIRE(n == twip::config::param_fields().size());
  REQUIRE(store.save(words, n) == twip::config::SaveResult::kOk);
  ParamServer s(flash, FirmwareConfig{});
  CHECK(s.boot() == StoreSource::kDefaults);
  CHECK(s.stored_rejected());
  CHECK(ParamServer::same(s.booted(), FirmwareConfig{}));
  // AND a copy of a shorter payload (another table) is not read
  FakeFlash other(2, kSectorWords);
  twip::config::ParamStore store2(other, twip::config::ParamStore::Params{0, 1, twip::config::table_schema()});
  REQUIRE(store2.save(words, n - 1) == twip::config::SaveResult::kOk);
  ParamServer s2(other, FirmwareConfig{});
  CHECK(s2.boot() == StoreSource::kDefaults);
  CHECK(s2.stored_rejected());
}

TEST_CASE("GIVEN a flash that fails WHEN saved THEN store failed is answered and the old copy still boots") {
  FakeFlash flash(2, kSectorWords);
  ParamServer s(flash, FirmwareConfig{});
  s.boot();
  REQUIRE(set(s, "motor.slew", 500.0f) == ParamReason::kOk);
  REQUIRE(ask(s, ParamOp::kSave).reason == ParamReason::kOk);
  REQUIRE(set(s, "motor.slew", 250.0f) == ParamReason::kOk);
  flash.cut_power_after(3);
  CHECK(ask(s, ParamOp::kSave).reason == ParamReason::kStoreFailed);
  flash.power_on();
  ParamServer after(flash, FirmwareConfig{});
  CHECK(after.boot() == StoreSource::kSectorA);
  CHECK(after.booted().torque_slew_nmps == 500.0f);
}

TEST_CASE("GIVEN request frames WHEN handled THEN answered by frame; malformed ones counted, bad op and NaN refused") {
  FakeFlash flash(2, kSectorWords);
  ParamServer s(flash, FirmwareConfig{});
  s.boot();
  twip::hal::CanFrame answer;
  REQUIRE(s.handle(twip::protocol::encode_param_request({ParamOp::kGet, 42, index_of("robot.r"), 0.0f}), true, answer));
  auto d = twip::protocol::decode_param_response(answer);
  REQUIRE(d.ok());
  CHECK(d.value.seq == 42);
  CHECK(d.value.value == FirmwareConfig{}.robot.r);
  // a NaN set: not finite, with the running value
  twip::hal::CanFrame nan = twip::protocol::encode_param_request({ParamOp::kSet, 43, index_of("robot.r"), 0.0f});
  nan.data[6] = 0xC0;
  nan.data[7] = 0x7F;
  REQUIRE(s.handle(nan, true, answer));
  d = twip::protocol::decode_param_response(answer);
  REQUIRE(d.ok());
  CHECK(d.value.reason == ParamReason::kNotFinite);
  CHECK(d.value.seq == 43);
  // an unknown op
  twip::hal::CanFrame bad = twip::protocol::encode_param_request({ParamOp::kInfo, 44, 0, 0.0f});
  bad.data[0] = 0x0C;
  REQUIRE(s.handle(bad, true, answer));
  d = twip::protocol::decode_param_response(answer);
  REQUIRE(d.ok());
  CHECK(d.value.reason == ParamReason::kBadOp);
  CHECK(d.value.seq == 44);
  // a short frame: not answerable
  twip::hal::CanFrame shorty = bad;
  shorty.dlc = 3;
  CHECK_FALSE(s.handle(shorty, true, answer));
  CHECK(s.counters().malformed == 1);
  CHECK(s.counters().refused == 2);
  CHECK(s.counters().answered == 3);
  CHECK(s.running().robot.r == FirmwareConfig{}.robot.r);
}
