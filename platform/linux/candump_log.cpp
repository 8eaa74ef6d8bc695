#include "platform/linux/candump_log.hpp"

#include <time.h>

#include <cstdio>
#include <stdexcept>

namespace twip::platform {

size_t format_candump_line(char* out, size_t cap, uint64_t time_us, std::string_view iface,
                           const hal::CanFrame& frame) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  const unsigned dlc = frame.dlc > hal::kCanMaxDlc ? hal::kCanMaxDlc : frame.dlc;
  int n = std::snprintf(out, cap, "(%010llu.%06llu) %.*s ", static_cast<unsigned long long>(time_us / 1000000u),
                        static_cast<unsigned long long>(time_us % 1000000u), static_cast<int>(iface.size()),
                        iface.data());
  // After "(SECONDS.MICROS) IFACE " come at most 8 id digits, '#' and 2 hex digits a byte.
  if (n < 0 || static_cast<size_t>(n) + 10 + 2 * hal::kCanMaxDlc + 2 > cap) return 0;
  size_t len = static_cast<size_t>(n);
  if (frame.extended) {
    n = std::snprintf(out + len, cap - len, "%08X#", static_cast<unsigned>(frame.id & hal::kCanExtendedIdMask));
  } else {
    n = std::snprintf(out + len, cap - len, "%03X#", static_cast<unsigned>(frame.id & hal::kCanStandardIdMask));
  }
  if (n < 0) return 0;
  len += static_cast<size_t>(n);
  if (frame.remote) {
    out[len++] = 'R';
    if (dlc > 0) out[len++] = static_cast<char>('0' + dlc);
    return len;
  }
  for (unsigned i = 0; i < dlc; ++i) {
    out[len++] = kHex[frame.data[i] >> 4];
    out[len++] = kHex[frame.data[i] & 0xF];
  }
  return len;
}

std::string format_candump_line(uint64_t time_us, std::string_view iface, const hal::CanFrame& frame) {
  char buf[160];
  return std::string(buf, format_candump_line(buf, sizeof buf, time_us, iface, frame));
}

std::FILE* CandumpWriter::open(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("candump: cannot create '" + path + "'");
  return f;
}

CandumpWriter::CandumpWriter(const std::string& path, std::string iface, AsyncFileSink::WhenBehind when_behind)
    : sink_(open(path), when_behind), iface_(std::move(iface)) {
  if (iface_.size() > kMaxIfaceChars) throw std::runtime_error("candump: interface name '" + iface_ + "' is too long");
}

void CandumpWriter::write(uint64_t time_us, const hal::CanFrame& frame) {
  char line[64 + kMaxIfaceChars];
  const size_t n = format_candump_line(line, sizeof line - 1, time_us, iface_, frame);
  if (n == 0) return;
  line[n] = '\n';
  sink_.append(line, n + 1);
}

uint64_t wall_clock_us() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1000000u + static_cast<uint64_t>(ts.tv_nsec) / 1000u;
}

uint64_t lockstep_epoch_base_us() { return wall_clock_us() / 1000000u * 1000000u; }

CandumpTap::CandumpTap(std::unique_ptr<CanBackend> inner, std::unique_ptr<CandumpWriter> writer, TimeSource now_us)
    : inner_(std::move(inner)), writer_(std::move(writer)), now_us_(std::move(now_us)) {}

hal::CanResult CandumpTap::send(const hal::CanFrame& frame) {
  const hal::CanResult r = inner_->send(frame);
  if (r == hal::CanResult::kOk) writer_->write(now_us_(), frame);
  return r;
}

hal::CanResult CandumpTap::receive(hal::CanFrame& frame, uint32_t timeout_us) {
  const hal::CanResult r = inner_->receive(frame, timeout_us);
  if (r == hal::CanResult::kOk) writer_->write(now_us_(), frame);
  return r;
}

hal::CanErrorStatus CandumpTap::error_status() const { return inner_->error_status(); }

std::string CandumpTap::describe() const { return inner_->describe() + " (logged)"; }

}  // namespace twip::platform
