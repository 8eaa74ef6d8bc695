// The operator link: which drive-command frames are applied, how rejections are counted,
// and the Command each tick gets (request level, remote speed/yaw rate, freshness).
#include <doctest/doctest.h>

#include <string>

#include "firmware/app/operator_link.hpp"
#include "firmware/protocol/drive_command.hpp"

using namespace twip;
using twip::app::OperatorLink;
using twip::protocol::DriveCommand;
using twip::protocol::OperatorRequest;

namespace {

OperatorLink::Params link_params() {
  OperatorLink::Params p;
  p.dt_s = 0.001f;
  p.timeout_s = 0.3f;
  return p;
}

hal::CanFrame drive(uint8_t counter, OperatorRequest r = OperatorRequest::kNone, float speed = 0.0f,
                    float yaw = 0.0f) {
  return protocol::encode_drive_command(DriveCommand{speed, yaw, r, counter});
}

}  // namespace

TEST_CASE("GIVEN valid frames in sequence WHEN ticked THEN each is applied once as a fresh remote command with its request level") {
  OperatorLink link(link_params());
  Command configured;
  configured.reference = ReferenceMode::kRemote;
  configured.controller = ControllerKind::kLqr;
  link.accept(drive(5, OperatorRequest::kArm, 0.25f, -0.5f));
  Command c = link.command(configured);
  CHECK(c.controller == ControllerKind::kLqr);
  CHECK(c.reference == ReferenceMode::kRemote);
  CHECK(c.request == ModeRequest::kArm);
  CHECK(c.remote_fresh);
  CHECK(c.remote_speed_mps == doctest::Approx(0.25f));
  CHECK(c.remote_yaw_rate_radps == doctest::Approx(-0.5f));
  // THEN the next tick without a frame holds the level but is no new remote command
  c = link.command(configured);
  CHECK(c.request == ModeRequest::kArm);
  CHECK_FALSE(c.remote_fresh);
  link.accept(drive(6, OperatorRequest::kNone, 0.5f));
  c = link.command(configured);
  CHECK(c.request == ModeRequest::kNone);
  CHECK(c.remote_speed_mps == doctest::Approx(0.5f));
  CHECK(link.counters().applied == 2u);
}

TEST_CASE("GIVEN a bad checksum, an out-of-range speed and a bad request byte WHEN taken THEN each is counted by its reason and never applied") {
  OperatorLink link(link_params());
  link.accept(drive(0, OperatorRequest::kNone));
  link.command(Command{});
  hal::CanFrame crc = drive(1, OperatorRequest::kArm, 1.0f);
  crc.data[7] ^= 0x01;
  link.accept(crc);
  hal::CanFrame range = drive(1, OperatorRequest::kArm, 2.5f);  // beyond 2 m/s
  link.accept(range);
  hal::CanFrame format = drive(1, OperatorRequest::kArm);
  format.dlc = 7;
  link.accept(format);
  const Command c = link.command(Command{});
  CHECK(c.request == ModeRequest::kNone);
  CHECK_FALSE(c.remote_fresh);
  CHECK(link.counters().bad_checksum == 1u);
  CHECK(link.counters().out_of_range == 1u);
  CHECK(link.counters().bad_format == 1u);
  CHECK(link.counters().applied == 1u);
}

TEST_CASE("GIVEN a repeated and a skipped counter WHEN taken THEN neither is applied; the sequence restarts after the skip") {
  OperatorLink link(link_params());
  link.accept(drive(3, OperatorRequest::kNone, 0.1f));
  link.command(Command{});
  link.accept(drive(3, OperatorRequest::kArm, 0.2f));  // a replay of counter 3
  CHECK(link.command(Command{}).request == ModeRequest::kNone);
  CHECK(link.counters().repeated_counter == 1u);
  link.accept(drive(6, OperatorRequest::kArm, 0.3f));  // 4 and 5 lost
  Command c = link.command(Command{});
  CHECK(c.request == ModeRequest::kNone);
  CHECK_FALSE(c.remote_fresh);
  CHECK(link.counters().skipped_counter == 1u);
  link.accept(drive(7, OperatorRequest::kArm, 0.3f));  // in sequence after the skip
  c = link.command(Command{});
  CHECK(c.request == ModeRequest::kArm);
  CHECK(c.remote_speed_mps == doctest::Approx(0.3f));
  // AND the counter wraps from 15 to 0
  for (uint8_t k = 8; k <= 15; ++k) link.accept(drive(k));
  link.accept(drive(0, OperatorRequest::kDisarm));
  CHECK(link.command(Command{}).request == ModeRequest::kDisarm);
  CHECK(link.counters().applied == 11u);
}

TEST_CASE("GIVEN no frame for the timeout WHEN ticked THEN the link is not fresh, the last level is held, and any counter restarts it") {
  OperatorLink link(link_params());
  CHECK_FALSE(link.fresh());
  link.accept(drive(9, OperatorRequest::kArm, 0.4f));
  link.command(Command{});
  for (int i = 0; i < 300; ++i) link.command(Command{});
  CHECK(link.fresh());  // 300 ticks old: at the 0.3 s limit
  link.command(Command{});
  CHECK_FALSE(link.fresh());
  // THEN the held arm is not turned into a released button (no kNone the operator did not send)
  CHECK(link.command(Command{}).request == ModeRequest::kArm);
  // AND after the gap any counter is accepted
  link.accept(drive(2, OperatorRequest::kNone));
  CHECK(link.command(Command{}).request == ModeRequest::kNone);
  CHECK(link.fresh());
  CHECK(link.counters().skipped_counter == 0u);
}

TEST_CASE("validate names the bad field") {
  OperatorLink::Params p = link_params();
  CHECK(p.validate() == nullptr);
  p.timeout_s = 0.0f;
  CHECK(std::string(p.validate()) == "timeout_s");
  p = link_params();
  p.dt_s = -1.0f;
  CHECK(std::string(p.validate()) == "dt_s");
}
