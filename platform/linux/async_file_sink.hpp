#pragma once
// A file written by a background thread, so the real-time loop never waits on the disk.
// append() copies a record into the active buffer; a buffer past its chunk size is handed
// to the writer thread, which writes it, flushes and hands it back empty. When the writer
// is behind (it still holds the other buffer), the active buffer takes up to one more chunk;
// past that, kWait blocks the caller (lockstep: simulated time, nothing may be lost) and
// kDrop drops the record and counts it (real time: the tick comes first). No allocation
// after construction.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <thread>
#include <vector>

namespace twip::platform {

class AsyncFileSink {
 public:
  enum class WhenBehind { kWait, kDrop };
  static constexpr size_t kMinChunkBytes = 4096;

  // Takes `file` (an open stdio stream) and closes it in close(). chunk_bytes is raised to
  // kMinChunkBytes; a record must be shorter than that.
  AsyncFileSink(std::FILE* file, WhenBehind policy, size_t chunk_bytes = size_t{1} << 20);
  ~AsyncFileSink();
  AsyncFileSink(const AsyncFileSink&) = delete;
  AsyncFileSink& operator=(const AsyncFileSink&) = delete;

  // Appends the record whole, or (kDrop, writer behind) not at all: false when dropped.
  bool append(const char* data, size_t n);
  // Writes everything appended so far and waits until it is flushed to the file.
  void flush();
  // flush(), stop the writer, close the file. Idempotent; the destructor calls it.
  void close();

  uint64_t dropped_records() const { return dropped_; }
  bool write_failed() const { return failed_.load(); }  // an fwrite or fflush failed (disk full, ...)

 private:
  bool hand_off(bool wait);  // active_ -> writer; false when the writer is busy and !wait
  void run();

  std::FILE* file_;
  const WhenBehind policy_;
  const size_t chunk_bytes_;
  std::vector<char> active_;   // the appending thread's
  std::vector<char> pending_;  // the writer's while busy_
  std::mutex mutex_;
  std::condition_variable work_;
  std::condition_variable done_;
  bool busy_ = false;
  bool stopping_ = false;
  bool closed_ = false;
  uint64_t dropped_ = 0;
  std::atomic<bool> failed_{false};
  std::thread writer_;
};

}  // namespace twip::platform
