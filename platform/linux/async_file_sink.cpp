#include "platform/linux/async_file_sink.hpp"

#include <algorithm>

namespace twip::platform {

AsyncFileSink::AsyncFileSink(std::FILE* file, WhenBehind policy, size_t chunk_bytes)
    : file_(file), policy_(policy), chunk_bytes_(std::max(chunk_bytes, kMinChunkBytes)) {
  active_.reserve(2 * chunk_bytes_);
  pending_.reserve(2 * chunk_bytes_);
  writer_ = std::thread([this] { run(); });
}

AsyncFileSink::~AsyncFileSink() { close(); }

bool AsyncFileSink::append(const char* data, size_t n) {
  if (closed_) return false;
  if (active_.size() + n > chunk_bytes_ && !hand_off(false)) {
    // The writer still holds the other buffer: use this one's second chunk, then wait or drop.
    if (active_.size() + n > active_.capacity()) {
      if (policy_ == WhenBehind::kDrop) {
        ++dropped_;
        return false;
      }
      hand_off(true);
    }
  }
  active_.insert(active_.end(), data, data + n);
  return true;
}

bool AsyncFileSink::hand_off(bool wait) {
  std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
  if (wait) {
    lock.lock();
    done_.wait(lock, [this] { return !busy_; });
  } else if (!lock.try_lock() || busy_) {
    return false;
  }
  active_.swap(pending_);  // pending_ came back empty, with its capacity
  busy_ = true;
  lock.unlock();
  work_.notify_one();
  return true;
}

void AsyncFileSink::flush() {
  if (closed_) return;
  if (!active_.empty()) hand_off(true);
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return !busy_; });
}

void AsyncFileSink::close() {
  if (closed_) return;
  flush();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  work_.notify_one();
  writer_.join();
  if (std::fclose(file_) != 0) failed_ = true;
  closed_ = true;
}

void AsyncFileSink::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    work_.wait(lock, [this] { return busy_ || stopping_; });
    if (!busy_) return;
    lock.unlock();
    if (!pending_.empty() && std::fwrite(pending_.data(), 1, pending_.size(), file_) != pending_.size())
      failed_ = true;
    if (std::fflush(file_) != 0) failed_ = true;
    pending_.clear();
    lock.lock();
    busy_ = false;
    done_.notify_all();
  }
}

}  // namespace twip::platform
