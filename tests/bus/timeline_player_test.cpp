#include <doctest/doctest.h>

#include <vector>

#include "firmware/protocol/drive_command.hpp"
#include "sim_host/bus/drive_command_sender.hpp"
#include "sim_host/bus/timeline_player.hpp"

using namespace twip::sim;
using twip::protocol::decode_drive_command;
using twip::protocol::DriveCommand;
using twip::protocol::OperatorRequest;

namespace {

OperatorStep step(double t, double speed, double yaw, OperatorRequest r, bool silent = false) {
  OperatorStep s;
  s.t_s = t;
  s.speed_mps = speed;
  s.yaw_rate_radps = yaw;
  s.request = r;
  s.silent = silent;
  return s;
}

struct Sent {
  uint32_t tick;
  DriveCommand command;
};

std::vector<Sent> play(const OperatorTimeline& t, double tick_s, uint32_t ticks) {
  TimelinePlayer p(t, tick_s);
  std::vector<Sent> out;
  for (uint32_t k = 0; k < ticks; ++k) {
    if (const auto f = p.frame_for(k)) {
      const auto d = decode_drive_command(*f);
      REQUIRE(d.ok());
      out.push_back({k, d.value});
    }
  }
  return out;
}

}  // namespace

TEST_CASE("the remote's counter runs +1 mod 16 from 0, one per frame") {
  DriveCommandSender s;
  for (int i = 0; i < 40; ++i) {
    DriveCommand c;
    c.counter = 9;  // ignored: the sender owns the sequence
    const auto d = decode_drive_command(s.next(c));
    REQUIRE(d.ok());
    CHECK(d.value.counter == i % 16);
  }
}

TEST_CASE("GIVEN the default timeline at 1 kHz WHEN the firmware says arm_ready at tick 95 THEN the remote sends "
          "none every 20 ticks until then and arm from the next frame on") {
  TimelinePlayer p(OperatorTimeline::arm_at_start(), 0.001);
  std::vector<Sent> sent;
  for (uint32_t k = 0; k < 141; ++k) {
    p.observe_arm_ready(k >= 95);
    if (const auto f = p.frame_for(k)) {
      const auto d = decode_drive_command(*f);
      REQUIRE(d.ok());
      sent.push_back({k, d.value});
    }
  }
  REQUIRE(sent.size() == 8);  // ticks 0, 20, ..., 140: 50 Hz
  for (size_t i = 0; i < sent.size(); ++i) {
    CHECK(sent[i].tick == 20 * i);
    CHECK(sent[i].command.counter == i);
    CHECK(sent[i].command.speed_mps == 0.0f);
    CHECK(sent[i].command.yaw_rate_radps == 0.0f);
  }
  for (size_t i = 0; i < 5; ++i) CHECK(sent[i].command.request == OperatorRequest::kNone);
  CHECK(sent[5].command.request == OperatorRequest::kArm);
  CHECK(sent[6].command.request == OperatorRequest::kArm);
  CHECK(sent[7].command.request == OperatorRequest::kArm);
}

TEST_CASE("GIVEN a when_ready arm WHEN the ready light flickers off after the press THEN the operator keeps the button "
          "held; a firmware that never gets ready is never sent arm") {
  TimelinePlayer held(OperatorTimeline::arm_at_start(), 0.001);
  held.observe_arm_ready(true);
  REQUIRE(held.command_for(0)->request == OperatorRequest::kArm);
  held.observe_arm_ready(false);  // armed: STANDBY's ready flag drops
  CHECK(held.command_for(20)->request == OperatorRequest::kArm);
  TimelinePlayer never(OperatorTimeline::arm_at_start(), 0.001);
  for (uint32_t k = 0; k < 10000; k += 20) REQUIRE(never.command_for(k)->request == OperatorRequest::kNone);
}

TEST_CASE("targets, requests and silence follow the timeline; the counter does not skip over a silence") {
  OperatorTimeline t;
  t.steps = {step(0.1, 0.0, 0.0, OperatorRequest::kArm), step(0.2, 0.5, -0.25, OperatorRequest::kNone),
             step(0.3, 0.5, 0.0, OperatorRequest::kNone, true), step(0.4, 0.0, 0.0, OperatorRequest::kEstop)};
  const auto sent = play(t, 0.001, 461);
  // nothing before 0.1 s; 0.10, 0.12, ... 0.28; silence 0.30-0.38; 0.40 .. 0.46
  std::vector<uint32_t> ticks;
  for (const auto& s : sent) ticks.push_back(s.tick);
  CHECK(ticks == std::vector<uint32_t>{100, 120, 140, 160, 180, 200, 220, 240, 260, 280, 400, 420, 440, 460});
  CHECK(sent[4].command.request == OperatorRequest::kArm);
  CHECK(sent[5].command.speed_mps == doctest::Approx(0.5f));
  CHECK(sent[5].command.yaw_rate_radps == doctest::Approx(-0.25f));
  CHECK(sent[5].command.request == OperatorRequest::kNone);
  CHECK(sent[10].command.request == OperatorRequest::kEstop);
  // the radio's counter continues after the gap (the receiver sees a gap in time, not a skip)
  CHECK(sent[10].command.counter == 10);
}

TEST_CASE("the frame period is 20 ms of the run's tick") {
  CHECK(TimelinePlayer(OperatorTimeline{}, 0.001).period_ticks() == 20);
  CHECK(TimelinePlayer(OperatorTimeline{}, 0.002).period_ticks() == 10);
  CHECK(TimelinePlayer(OperatorTimeline{}, 0.05).period_ticks() == 1);
  CHECK_THROWS_AS(TimelinePlayer(OperatorTimeline{}, 0.0), std::invalid_argument);
}
