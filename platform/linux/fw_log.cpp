#include "platform/linux/fw_log.hpp"

#include <stdexcept>

namespace twip::platform {

namespace {
constexpr size_t kRowBytes = 192;
constexpr const char* kHeader =
    "tick,mode,fault,theta_b_rad,dtheta_b_radps,pos_m,pos_ref_m,vel_mps,vel_ref_mps,theta_b_ref_rad,"
    "alpha_hat_rad,tau_cmd_nm,torque_left_nm,torque_right_nm,enable,period_us,wake_latency_us,compute_us,"
    "overruns\n";
}  // namespace

std::FILE* FwLog::open(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error(path + ": cannot open the log for writing");
  return f;
}

FwLog::FwLog(const std::string& path, AsyncFileSink::WhenBehind when_behind) : sink_(open(path), when_behind) {
  sink_.append(kHeader, std::char_traits<char>::length(kHeader));
}

void FwLog::append(uint32_t tick, const ControlOutput& out, const hal::LoopTiming& timing) {
  const Telemetry& t = out.telemetry;
  char row[kRowBytes * 2];
  const int n = std::snprintf(
      row, sizeof row, "%u,%u,%u,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%d,%u,%u,%u,%u\n", tick,
      static_cast<unsigned>(t.mode), static_cast<unsigned>(t.fault), static_cast<double>(t.theta_b_rad),
      static_cast<double>(t.dtheta_b_radps), static_cast<double>(t.pos_m), static_cast<double>(t.pos_ref_m),
      static_cast<double>(t.vel_mps), static_cast<double>(t.vel_ref_mps), static_cast<double>(t.theta_b_ref_rad),
      static_cast<double>(t.alpha_hat_rad), static_cast<double>(t.tau_cmd_nm),
      static_cast<double>(out.actuator.torque_nm[kLeftWheel]), static_cast<double>(out.actuator.torque_nm[kRightWheel]),
      out.actuator.enable ? 1 : 0, timing.period_us, timing.wake_latency_us, timing.compute_us, timing.overruns);
  if (n > 0) sink_.append(row, static_cast<size_t>(n));
}

}  // namespace twip::platform
