#include "platform/linux/slcan_serial_bus.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <stdexcept>
#include <termios.h>
#include <time.h>
#include <unistd.h>

namespace twip::platform {
namespace {

constexpr int kIdlePollMs = 1;      // SlcanCanBus re-checks its timeout after each idle()
constexpr int kWriteWaitMs = 100;   // a tty that does not drain in this long has failed

int open_tty(const SlcanSerialParams& p) {
  if (slcan::bitrate_code(p.bitrate) == 0)
    throw std::invalid_argument("SLCAN: bitrate " + std::to_string(p.bitrate) +
                                " has no S code (10000, 20000, 50000, 100000, 125000, 250000, 500000, 800000, 1000000)");
  const int fd = ::open(p.device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("SLCAN: cannot open '" + p.device + "': " + std::strerror(errno));
  termios tio{};
  if (tcgetattr(fd, &tio) != 0) {
    const int e = errno;
    ::close(fd);
    throw std::runtime_error("SLCAN: '" + p.device + "' is not a serial device: " + std::strerror(e));
  }
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  cfsetispeed(&tio, B115200);  // a USB CDC adapter ignores it; a UART one runs at 115200
  cfsetospeed(&tio, B115200);
  if (tcsetattr(fd, TCSANOW, &tio) != 0) {
    const int e = errno;
    ::close(fd);
    throw std::runtime_error("SLCAN: cannot configure '" + p.device + "': " + std::strerror(e));
  }
  tcflush(fd, TCIOFLUSH);
  return fd;
}

}  // namespace

size_t SlcanSerialBus::Port::write(const char* bytes, size_t n) {
  size_t done = 0;
  while (done < n && !gone_) {
    const ssize_t k = ::write(fd_, bytes + done, n - done);
    if (k > 0) {
      done += static_cast<size_t>(k);
      continue;
    }
    if (k < 0 && errno != EAGAIN && errno != EINTR) {
      gone_ = true;
      break;
    }
    pollfd pfd{fd_, POLLOUT, 0};
    if (::poll(&pfd, 1, kWriteWaitMs) <= 0) break;
  }
  return done;
}

bool SlcanSerialBus::Port::read_byte(uint8_t& byte) {
  if (pos_ == len_) {
    if (gone_) return false;
    const ssize_t k = ::read(fd_, buf_, sizeof buf_);
    if (k <= 0) {
      // 0 or EIO: the other end hung up (adapter unplugged, pty master closed)
      if (k == 0 || (errno != EAGAIN && errno != EINTR)) gone_ = true;
      return false;
    }
    pos_ = 0;
    len_ = static_cast<size_t>(k);
  }
  byte = buf_[pos_++];
  return true;
}

void SlcanSerialBus::Port::idle() {
  if (gone_) return;
  pollfd pfd{fd_, POLLIN, 0};
  ::poll(&pfd, 1, kIdlePollMs);
}

uint64_t SlcanSerialBus::SteadyClock::now_ns() const {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000000000u + static_cast<uint64_t>(ts.tv_nsec);
}

SlcanSerialBus::SlcanSerialBus(const SlcanSerialParams& params)
    : params_(params), fd_(open_tty(params)), port_(fd_), bus_(port_, clock_) {
  if (bus_.open(params_.bitrate) != hal::CanResult::kOk) {
    ::close(fd_);
    throw std::runtime_error("SLCAN: '" + params_.device + "' did not take the open commands");
  }
}

SlcanSerialBus::~SlcanSerialBus() {
  if (!port_.gone()) bus_.close();
  ::close(fd_);
}

hal::CanResult SlcanSerialBus::send(const hal::CanFrame& frame) {
  if (port_.gone()) return hal::CanResult::kError;
  return bus_.send(frame);
}

hal::CanResult SlcanSerialBus::receive(hal::CanFrame& frame, uint32_t timeout_us) {
  if (port_.gone()) return hal::CanResult::kError;
  const hal::CanResult r = bus_.receive(frame, timeout_us);
  if (r == hal::CanResult::kTimeout && port_.gone()) return hal::CanResult::kError;
  return r;
}

std::string SlcanSerialBus::describe() const {
  return "slcan:" + params_.device + " at " + std::to_string(params_.bitrate) + " bit/s";
}

}  // namespace twip::platform
