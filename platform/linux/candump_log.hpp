#pragma once
// Bus logs in candump's -L format, one frame a line, which can-utils' canplayer replays
// and log2asc converts:  (SECONDS.MICROS) IFACE ID#DATA
// ID is 3 hex digits (standard) or 8 (extended); DATA is uppercase hex without separators;
// a remote frame is ID#R followed by its length digit when non-zero.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "platform/linux/async_file_sink.hpp"
#include "platform/linux/can_backend.hpp"

namespace twip::platform {

std::string format_candump_line(uint64_t time_us, std::string_view iface, const hal::CanFrame& frame);
// The same line into `out` (no allocation); returns its length, 0 if `cap` is too small.
size_t format_candump_line(char* out, size_t cap, uint64_t time_us, std::string_view iface, const hal::CanFrame& frame);

// Written by a background thread (AsyncFileSink): kWait never loses a line, kDrop (real
// time) drops and counts the lines that find the writer behind.
class CandumpWriter {
 public:
  static constexpr size_t kMaxIfaceChars = 32;
  // Throws std::runtime_error if the file cannot be created or iface is longer than kMaxIfaceChars.
  CandumpWriter(const std::string& path, std::string iface,
                AsyncFileSink::WhenBehind when_behind = AsyncFileSink::WhenBehind::kWait);
  void write(uint64_t time_us, const hal::CanFrame& frame);
  void flush() { sink_.flush(); }
  uint64_t dropped_lines() const { return sink_.dropped_records(); }

 private:
  static std::FILE* open(const std::string& path);
  AsyncFileSink sink_;
  std::string iface_;
};

// Microseconds since the Unix epoch (CLOCK_REALTIME), what candump itself stamps.
uint64_t wall_clock_us();

// The epoch base of a lockstep log: the wall clock at the start of the run, rounded down to
// a whole second. A lockstep line is stamped base + simulated time, so its microseconds are
// the simulated time's and the run log's t_s keeps the simulated time itself. can-utils'
// log2asc (Debian 12) misreads a log that starts near time 0 (it repeats its header and
// shifts the times), which is why the simulated time is not written bare.
uint64_t lockstep_epoch_base_us();

// A backend that logs every frame it sends and receives, then passes it on.
class CandumpTap : public CanBackend {
 public:
  using TimeSource = std::function<uint64_t()>;  // us for the log's timestamps
  CandumpTap(std::unique_ptr<CanBackend> inner, std::unique_ptr<CandumpWriter> writer,
             TimeSource now_us = wall_clock_us);

  hal::CanResult send(const hal::CanFrame& frame) override;
  hal::CanResult receive(hal::CanFrame& frame, uint32_t timeout_us) override;
  hal::CanErrorStatus error_status() const override;
  std::string describe() const override;
  CanBackend& inner() { return *inner_; }
  void flush() { writer_->flush(); }
  uint64_t dropped_lines() const { return writer_->dropped_lines(); }

 private:
  std::unique_ptr<CanBackend> inner_;
  std::unique_ptr<CandumpWriter> writer_;
  TimeSource now_us_;
};

}  // namespace twip::platform
