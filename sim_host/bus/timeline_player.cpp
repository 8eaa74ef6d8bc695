#include "sim_host/bus/timeline_player.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace twip::sim {

TimelinePlayer::TimelinePlayer(const OperatorTimeline& timeline, double tick_s)
    : operator_(timeline), tick_s_(tick_s), period_ticks_(1) {
  if (!(tick_s > 0.0) || !std::isfinite(tick_s)) throw std::invalid_argument("timeline player: tick must be positive");
  period_ticks_ = static_cast<uint32_t>(std::max(1.0, std::round(kDriveCommandPeriod_s / tick_s)));
}

std::optional<protocol::DriveCommand> TimelinePlayer::command_for(uint32_t tick) {
  // The operator watches the ready light every tick, not only when a frame is due.
  const auto c = operator_.command_at(static_cast<double>(tick) * tick_s_, arm_ready_);
  if (tick % period_ticks_ != 0) return std::nullopt;
  return c;
}

std::optional<hal::CanFrame> TimelinePlayer::frame_for(uint32_t tick) {
  const auto c = command_for(tick);
  if (!c) return std::nullopt;
  return sender_.next(*c);
}

}  // namespace twip::sim
