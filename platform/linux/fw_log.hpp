#pragma once
// twip-fw's --log: one CSV row per tick of what the firmware saw and did, written by a
// background thread (AsyncFileSink) so the loop never waits on the disk. In lockstep a
// full buffer waits for the disk (nothing is lost); in real time a row that finds both
// buffers full is dropped and counted.

#include <cstdint>
#include <cstdio>
#include <string>

#include "hal/loop_timing.hpp"
#include "hal/types/control_output.hpp"
#include "platform/linux/async_file_sink.hpp"

namespace twip::platform {

class FwLog {
 public:
  // Throws std::runtime_error naming the path when it cannot be created.
  FwLog(const std::string& path, AsyncFileSink::WhenBehind when_behind);

  void append(uint32_t tick, const ControlOutput& out, const hal::LoopTiming& timing);
  // Writes what is left and closes the file.
  void close() { sink_.close(); }
  uint64_t dropped_rows() const { return sink_.dropped_records(); }
  bool write_failed() const { return sink_.write_failed(); }

 private:
  static std::FILE* open(const std::string& path);
  AsyncFileSink sink_;
};

}  // namespace twip::platform
