#include "platform/linux/rt_clock.hpp"

#include <fcntl.h>
#include <sched.h>
#include <sys/mman.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace twip::platform {

namespace {

timespec to_timespec(uint64_t ns) {
  return timespec{static_cast<time_t>(ns / 1000000000u), static_cast<long>(ns % 1000000000u)};
}

uint32_t to_us(uint64_t ns) { return static_cast<uint32_t>(std::min<uint64_t>(ns / 1000u, UINT32_MAX)); }

}  // namespace

uint64_t MonotonicClock::now_ns() const {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000000000u + static_cast<uint64_t>(ts.tv_nsec);
}

void MonotonicClock::sleep_until_ns(uint64_t t_ns) {
  const timespec at = to_timespec(t_ns);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &at, nullptr) == EINTR) {
  }
}

RealtimeProcess::RealtimeProcess(int priority) {
  std::string refused;
  const auto refuse = [&refused](const std::string& what, int err) {
    refused += (refused.empty() ? "" : " and ") + what + " (" + std::strerror(err) + ")";
  };
  sched_param sp{};
  sp.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0) {
    const int err = errno;
    refuse("SCHED_FIFO " + std::to_string(priority), err);
  }
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) refuse("mlockall", errno);
  // PM QoS, as cyclictest does: keep every CPU out of idle states slower than 0 us to leave.
  // The request holds while the file stays open.
  qos_fd_ = open("/dev/cpu_dma_latency", O_WRONLY | O_CLOEXEC);
  const int32_t zero_us = 0;
  if (qos_fd_ < 0 || write(qos_fd_, &zero_us, sizeof zero_us) != static_cast<ssize_t>(sizeof zero_us)) {
    refuse("/dev/cpu_dma_latency", errno);
  }
  if (!refused.empty()) warning_ = "not permitted: " + refused + "; running without, expect more jitter";
}

RealtimeProcess::~RealtimeProcess() {
  if (qos_fd_ >= 0) close(qos_fd_);
}

RtTicker::RtTicker(uint32_t period_ns, TickClock& clock) : clock_(clock), period_ns_(period_ns) {
  next_ns_ = clock_.now_ns() + period_ns_;
}

hal::LoopTiming RtTicker::wait_next(bool& overran) {
  // The previous tick's deadline is this tick's start.
  const bool ran_late = ticks_ > 0 && done_ns_ > next_ns_;
  clock_.sleep_until_ns(next_ns_);
  prev_woke_ns_ = woke_ns_;
  woke_ns_ = clock_.now_ns();
  const uint64_t latency = woke_ns_ > next_ns_ ? woke_ns_ - next_ns_ : 0u;
  wake_.record_ns(latency);

  hal::LoopTiming t;
  t.period_us = ticks_ == 0 ? 0u : to_us(woke_ns_ - prev_woke_ns_);
  t.wake_latency_us = to_us(latency);
  t.compute_us = last_.compute_us;
  // Ticks whose start has already passed are skipped, never run back to back.
  const uint64_t passed = latency / period_ns_;  // starts after this one that are already due
  const bool skipped = passed > 0;
  skipped_ticks_ += passed;
  next_ns_ += (passed + 1) * period_ns_;
  overran = ran_late || skipped;
  if (overran) ++overruns_;
  if (ran_late) ++late_finishes_;
  if (skipped) ++late_wakeups_;
  t.overruns = overruns_;
  last_ = t;
  ++ticks_;
  return t;
}

void RtTicker::end_of_work() {
  done_ns_ = clock_.now_ns();
  const uint64_t work = done_ns_ - woke_ns_;
  compute_.record_ns(work);
  last_.compute_us = to_us(work);
}

}  // namespace twip::platform
