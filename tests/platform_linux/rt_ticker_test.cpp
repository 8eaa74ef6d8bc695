// RtTicker's period keeping and overrun rules, driven by a scripted clock: each sleep wakes
// at its target plus the next scripted delay, and "work" advances the clock by hand. No real
// time is read, so these tests check the rules, never this machine's timing.
#include <doctest/doctest.h>

#include <deque>

#include "platform/linux/rt_clock.hpp"

using namespace twip;
using namespace twip::platform;

namespace {

constexpr uint32_t kPeriodNs = 1000000;  // 1 kHz
constexpr uint64_t kStartNs = 5000000000;

class ScriptedClock final : public TickClock {
 public:
  uint64_t now_ns() const override { return now_; }
  void sleep_until_ns(uint64_t t_ns) override {
    ++sleeps;
    if (t_ns > now_) now_ = t_ns;
    if (!wake_delays_ns.empty()) {
      now_ += wake_delays_ns.front();
      wake_delays_ns.pop_front();
    }
  }
  void work(uint64_t ns) { now_ += ns; }

  std::deque<uint64_t> wake_delays_ns;  // added to the wake-up of the coming sleeps, in order
  int sleeps = 0;

 private:
  uint64_t now_ = kStartNs;
};

}  // namespace

TEST_CASE("GIVEN on-time wake-ups and 100 us of work WHEN ticking THEN periods are exact and nothing overruns") {
  ScriptedClock clock;
  RtTicker ticker(kPeriodNs, clock);
  for (int n = 0; n < 5; ++n) {
    bool overran = true;
    const hal::LoopTiming t = ticker.wait_next(overran);
    CHECK_FALSE(overran);
    CHECK(clock.now_ns() == kStartNs + static_cast<uint64_t>(n + 1) * kPeriodNs);
    CHECK(t.period_us == (n == 0 ? 0u : 1000u));
    CHECK(t.wake_latency_us == 0u);
    CHECK(t.compute_us == (n == 0 ? 0u : 100u));  // the previous tick's work
    CHECK(t.overruns == 0u);
    clock.work(100000);
    ticker.end_of_work();
  }
  CHECK(ticker.ticks() == 5u);
  CHECK(ticker.overruns() == 0u);
  CHECK(ticker.compute().quantile_us(0.5) == doctest::Approx(100.0));
  CHECK(ticker.wake_latency().max_us() == doctest::Approx(0.0));
}

TEST_CASE("GIVEN a wake-up 3.5 periods late WHEN the tick runs THEN one overrun, the passed starts are skipped and "
          "the next tick is back on the grid") {
  ScriptedClock clock;
  RtTicker ticker(kPeriodNs, clock);
  bool overran = false;
  ticker.wait_next(overran);  // tick 0 at start + 1 ms
  ticker.end_of_work();

  clock.wake_delays_ns = {3500000};
  const hal::LoopTiming late = ticker.wait_next(overran);  // due at start + 2 ms, wakes at + 5.5 ms
  CHECK(overran);
  CHECK(late.wake_latency_us == 3500u);
  CHECK(late.period_us == 4500u);
  CHECK(late.overruns == 1u);
  CHECK(ticker.late_wakeups() == 1u);
  CHECK(ticker.late_finishes() == 0u);
  CHECK(ticker.skipped_ticks() == 3u);  // the starts at + 3, + 4 and + 5 ms were never run
  ticker.end_of_work();

  // WHEN the next tick waits THEN it sleeps to + 6 ms (not back to back) and is clean.
  const int sleeps_before = clock.sleeps;
  const hal::LoopTiming next = ticker.wait_next(overran);
  CHECK_FALSE(overran);
  CHECK(clock.sleeps == sleeps_before + 1);
  CHECK(clock.now_ns() == kStartNs + 6 * uint64_t{kPeriodNs});
  CHECK(next.wake_latency_us == 0u);
  CHECK(next.overruns == 1u);
}

TEST_CASE("GIVEN work that ends 200 us after the next tick's start WHEN the next tick waits THEN it runs at once "
          "and reports one overrun, with nothing skipped") {
  ScriptedClock clock;
  RtTicker ticker(kPeriodNs, clock);
  bool overran = false;
  ticker.wait_next(overran);
  clock.work(1200000);
  ticker.end_of_work();

  const hal::LoopTiming t = ticker.wait_next(overran);
  CHECK(overran);
  CHECK(t.compute_us == 1200u);
  CHECK(t.wake_latency_us == 200u);
  CHECK(ticker.late_finishes() == 1u);
  CHECK(ticker.late_wakeups() == 0u);
  CHECK(ticker.skipped_ticks() == 0u);
  clock.work(100000);
  ticker.end_of_work();

  // THEN one long tick is one overrun: the tick after it is on time and clean again.
  ticker.wait_next(overran);
  CHECK_FALSE(overran);
  CHECK(ticker.overruns() == 1u);
}

TEST_CASE("GIVEN a wake-up exactly one period late WHEN the tick runs THEN that start counts as passed: an overrun") {
  ScriptedClock clock;
  RtTicker ticker(kPeriodNs, clock);
  bool overran = false;
  ticker.wait_next(overran);
  ticker.end_of_work();
  clock.wake_delays_ns = {kPeriodNs};
  ticker.wait_next(overran);
  CHECK(overran);
  CHECK(ticker.skipped_ticks() == 1u);
}

TEST_CASE("timing statistics: quantiles at 1 us resolution, the exact maximum beyond the histogram's range") {
  TimingStats s;
  CHECK(s.quantile_us(0.99) == doctest::Approx(0.0));  // no samples
  for (int i = 1; i <= 1000; ++i) s.record_ns(static_cast<uint64_t>(i) * 1000u);  // 1 .. 1000 us
  CHECK(s.count() == 1000u);
  CHECK(s.quantile_us(0.5) == doctest::Approx(500.0));
  CHECK(s.quantile_us(0.99) == doctest::Approx(990.0));
  CHECK(s.quantile_us(0.999) == doctest::Approx(999.0));
  CHECK(s.max_us() == doctest::Approx(1000.0));
  s.record_ns(25'000'500);  // 25.0005 ms: past the 10 ms range, in the overflow bin
  CHECK(s.max_us() == doctest::Approx(25000.5));
  CHECK(s.quantile_us(1.0) == doctest::Approx(25000.5));
  CHECK(s.summary() == "p50 501 p99 991 p99.9 1000 max 25000.5");
}
