#include "sim_host/pil/slcan_socket_bus.hpp"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <thread>

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include "firmware/protocol/slcan_codec.hpp"

namespace twip::sim {

SlcanSocketBus::SlcanSocketBus(const std::string& path, int timeout_ms) {
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (path.size() >= sizeof(addr.sun_path)) throw std::runtime_error("socket path too long: " + path);
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd_ < 0) throw std::runtime_error(std::string("socket(AF_UNIX): ") + std::strerror(errno));
    if (::connect(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) == 0) return;
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    if (std::chrono::steady_clock::now() >= deadline)
      throw std::runtime_error("cannot connect to " + path + ": " + std::strerror(err));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

SlcanSocketBus::~SlcanSocketBus() {
  if (fd_ >= 0) ::close(fd_);
}

hal::CanResult SlcanSocketBus::send(const hal::CanFrame& frame) {
  const slcan::Line line = slcan::encode_frame(frame);
  if (line.size == 0 || peer_closed_) {
    ++status_.tx_failed;
    return hal::CanResult::kError;
  }
  size_t done = 0;
  while (done < line.size) {
    const ssize_t n = ::send(fd_, line.bytes.data() + done, line.size - done, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ++status_.tx_failed;
      return hal::CanResult::kError;
    }
    done += static_cast<size_t>(n);
  }
  return hal::CanResult::kOk;
}

bool SlcanSocketBus::take_buffered(hal::CanFrame& frame) {
  while (rx_pos_ < rx_.size()) {
    if (!reader_.push(rx_[rx_pos_++])) continue;
    const slcan::DecodedLine d = slcan::decode_line(reader_.line(), reader_.size());
    if (!d.ok()) {
      ++status_.rx_dropped;
      continue;
    }
    if (d.kind == slcan::LineKind::kError) ++status_.error_frames;
    if (d.kind != slcan::LineKind::kFrame) continue;
    frame = d.frame;
    return true;
  }
  return false;
}

hal::CanResult SlcanSocketBus::receive(hal::CanFrame& frame, uint32_t timeout_us) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::microseconds(timeout_us);
  for (;;) {
    if (take_buffered(frame)) return hal::CanResult::kOk;
    if (peer_closed_) return hal::CanResult::kError;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, left.count() > 0 ? static_cast<int>(left.count()) + 1 : 0);
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) return hal::CanResult::kError;
    if (ready == 0) {
      if (std::chrono::steady_clock::now() >= deadline) return hal::CanResult::kTimeout;
      continue;
    }
    uint8_t buf[4096];
    const ssize_t n = ::recv(fd_, buf, sizeof(buf), 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      peer_closed_ = true;
      continue;
    }
    rx_.assign(buf, buf + n);
    rx_pos_ = 0;
  }
}

hal::CanErrorStatus SlcanSocketBus::error_status() const {
  hal::CanErrorStatus s = status_;
  s.rx_dropped += reader_.dropped();
  return s;
}

}  // namespace twip::sim
