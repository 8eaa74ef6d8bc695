#include "sim_host/report/run_log.hpp"

#include <array>
#include <charconv>
#include <stdexcept>

namespace twip::sim {

namespace {

constexpr std::size_t kFlushBytes = std::size_t{1} << 20;

void append_digits(std::string& out, double v) {
  std::array<char, 32> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::general, 9);
  out.append(buf.data(), res.ptr);
}

void append_number(std::string& out, double v) {
  append_digits(out, v);
  out.push_back(',');
}

}  // namespace

const char* mode_name(Mode mode) {
  switch (mode) {
    case Mode::kBoot: return "boot";
    case Mode::kStandby: return "standby";
    case Mode::kBalance: return "balance";
    case Mode::kFault: return "fault";
  }
  return "unknown";
}

void append_run_log_row(std::string& out, const RunLogRow& r) {
  for (double v : {r.t_s, r.x_m, r.z_m, r.alpha_rad, r.theta_b_rad, r.dtheta_b_radps, r.theta_w_rad,
                   r.dtheta_w_radps, r.tau_cmd_nm, r.tau_applied_nm, r.pos_m, r.pos_ref_m, r.vel_mps,
                   r.vel_ref_mps, r.theta_b_ref_rad, r.alpha_hat_rad})
    append_number(out, v);
  out.append(r.mode);
  for (double v : {r.psi_rad, r.dpsi_radps, r.dpsi_ref_radps, r.plane_x_m, r.plane_y_m, r.tau_left_nm,
                   r.tau_right_nm}) {
    out.push_back(',');
    append_digits(out, v);
  }
  out.push_back(',');
  out.append(r.failure);
  out.push_back('\n');
}

RunLog::RunLog(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "wb")) {
  if (!file_) throw std::runtime_error(path + ": cannot open the run log for writing");
  buffer_.reserve(kFlushBytes + 512);
  buffer_.append(kRunLogHeader);
  buffer_.push_back('\n');
}

RunLog::~RunLog() {
  if (!file_) return;
  // A log abandoned without close() (an exception unwinding a run) keeps what it has.
  std::fwrite(buffer_.data(), 1, buffer_.size(), file_);
  std::fclose(file_);
}

void RunLog::append(const RunLogRow& row) {
  append_run_log_row(buffer_, row);
  if (buffer_.size() >= kFlushBytes) flush_buffer();
}

void RunLog::flush_buffer() {
  if (!buffer_.empty() && std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size())
    throw std::runtime_error(path_ + ": write failed");
  buffer_.clear();
}

void RunLog::close() {
  if (!file_) return;
  flush_buffer();
  const bool ok = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok) throw std::runtime_error(path_ + ": write failed");
}

}  // namespace twip::sim
