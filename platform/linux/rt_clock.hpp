#pragma once
// The real-time tick of twip-fw: CLOCK_MONOTONIC with absolute clock_nanosleep (no drift,
// no accumulated sleep error), SCHED_FIFO and mlockall when the process may have them.
// A tick that wakes or finishes after the next tick's start is an overrun: the missed
// ticks are skipped (never run back to back) and the count goes to the supervisor.

#include <cstdint>
#include <string>

#include "hal/clock.hpp"
#include "hal/loop_timing.hpp"
#include "platform/linux/timing_stats.hpp"

namespace twip::platform {

// A monotonic clock that can also sleep until an absolute time on itself.
class TickClock : public hal::Clock {
 public:
  // Returns once now_ns() >= t_ns (at once when t_ns has passed).
  virtual void sleep_until_ns(uint64_t t_ns) = 0;

 protected:
  ~TickClock() = default;
};

// CLOCK_MONOTONIC; sleeps with clock_nanosleep(TIMER_ABSTIME), resumed after signals.
class MonotonicClock final : public TickClock {
 public:
  uint64_t now_ns() const override;
  void sleep_until_ns(uint64_t t_ns) override;
};

// The process-wide real-time set-up, held for the object's life: SCHED_FIFO at `priority`,
// mlockall(MCL_CURRENT | MCL_FUTURE) and a zero CPU wake-up latency request
// (/dev/cpu_dma_latency, released when the object goes). warning() is "" when all took, else
// the one line saying what was refused (the loop still runs, with more jitter).
class RealtimeProcess {
 public:
  explicit RealtimeProcess(int priority);
  ~RealtimeProcess();
  RealtimeProcess(const RealtimeProcess&) = delete;
  RealtimeProcess& operator=(const RealtimeProcess&) = delete;

  const std::string& warning() const { return warning_; }

 private:
  int qos_fd_ = -1;
  std::string warning_;
};

class RtTicker {
 public:
  // The first tick starts one period after construction.
  RtTicker(uint32_t period_ns, TickClock& clock);

  // Sleeps until the next tick's start. Returns this tick's period and wake latency, the
  // previous tick's compute time and the overruns so far; `overran` when the previous tick
  // finished after this one's start or ticks had to be skipped.
  hal::LoopTiming wait_next(bool& overran);
  // Marks the end of this tick's work (compute time = now - wake-up).
  void end_of_work();

  const TimingStats& wake_latency() const { return wake_; }
  const TimingStats& compute() const { return compute_; }
  uint32_t overruns() const { return overruns_; }
  // The two causes of an overrun (one tick can have both, so they may sum to more):
  uint32_t late_wakeups() const { return late_wakeups_; }    // woke at or after the next tick's start
  uint32_t late_finishes() const { return late_finishes_; }  // work ended after the next tick's start
  uint64_t skipped_ticks() const { return skipped_ticks_; }  // tick starts passed over, never run
  uint64_t ticks() const { return ticks_; }

 private:
  TickClock& clock_;
  uint64_t period_ns_;
  uint64_t next_ns_ = 0;      // scheduled start of the coming tick
  uint64_t woke_ns_ = 0;      // wake-up of the current tick
  uint64_t prev_woke_ns_ = 0;
  uint64_t done_ns_ = 0;      // end of the current tick's work
  uint32_t overruns_ = 0;
  uint32_t late_wakeups_ = 0;
  uint32_t late_finishes_ = 0;
  uint64_t skipped_ticks_ = 0;
  uint64_t ticks_ = 0;
  hal::LoopTiming last_{};
  TimingStats wake_;
  TimingStats compute_;
};

}  // namespace twip::platform
