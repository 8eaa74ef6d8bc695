#include "sim_host/pil/firmware_replay.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "firmware/app/firmware_app.hpp"
#include "firmware/protocol/odrive_cansimple.hpp"
#include "platform/qemu-netduinoplus2/pil_config.hpp"

namespace twip::sim {

namespace {

// Serves the recorded plant frames in order, keeps what the firmware sends.
class ReplayBus final : public hal::CanBus {
 public:
  explicit ReplayBus(const std::vector<RecordedFrame>& record) : record_(record) {}
  hal::CanResult send(const hal::CanFrame& frame) override {
    sent_.push_back(frame);
    return hal::CanResult::kOk;
  }
  hal::CanResult receive(hal::CanFrame& frame, uint32_t) override {
    while (next_ < record_.size() && !record_[next_].to_firmware) ++next_;
    if (next_ == record_.size()) return hal::CanResult::kTimeout;
    frame = record_[next_++].frame;
    return hal::CanResult::kOk;
  }
  hal::CanErrorStatus error_status() const override { return {}; }
  const std::vector<hal::CanFrame>& sent() const { return sent_; }

 private:
  const std::vector<RecordedFrame>& record_;
  size_t next_ = 0;
  std::vector<hal::CanFrame> sent_;
};

bool is_torque(const hal::CanFrame& f) {
  return !f.extended && protocol::odrive::cmd_of(f.id) == static_cast<uint8_t>(protocol::odrive::Cmd::kSetInputTorque);
}

bool is_arming(const hal::CanFrame& f) {
  namespace od = protocol::odrive;
  const uint8_t cmd = od::cmd_of(f.id);
  return !f.extended && f.id < protocol::kSyncId &&
         (cmd == static_cast<uint8_t>(od::Cmd::kSetAxisState) || cmd == static_cast<uint8_t>(od::Cmd::kSetControllerMode));
}

float torque_of(const hal::CanFrame& f) {
  const auto d = protocol::odrive::decode_set_input_torque(f, protocol::odrive::node_of(f.id));
  return d.ok() ? d.value.torque_nm : NAN;
}

uint32_t bits_of(float v) {
  uint32_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

}  // namespace

TorqueComparison replay_on_host(const std::vector<RecordedFrame>& record) {
  const app::FirmwareAppParams params = qemu::pil_app_params();
  if (const char* bad = params.validate()) throw std::runtime_error(std::string("PIL configuration rejected: ") + bad);
  ReplayBus bus(record);
  app::FirmwareApp firmware(bus, params);
  qemu::PilParams store{params};  // the image's parameter server, so parameter requests are answered alike
  store.server.boot();
  firmware.serve_params(store.server);
  const hal::LoopTiming timing;
  // pil_main.cpp's loop, less the waiting: the record holds every frame the target took.
  firmware.start();
  for (;;) {
    uint32_t tick = 0;
    const app::SyncWait w = firmware.wait_sync(0, tick);
    if (w == app::SyncWait::kStopped) {
      firmware.stop();
      break;
    }
    if (w != app::SyncWait::kSync) break;
    firmware.step(timing, false);
  }

  std::vector<hal::CanFrame> target, host;
  for (const RecordedFrame& r : record) {
    if (!r.to_firmware && !is_arming(r.frame)) target.push_back(r.frame);
  }
  for (const hal::CanFrame& f : bus.sent()) {
    if (!is_arming(f)) host.push_back(f);
  }
  // The target re-arms while it waits for the plant at boot; arming frames carry no
  // numbers and are left out, everything else must pair up one to one.
  TorqueComparison c;
  size_t t = 0, h = 0;
  while (t < target.size() && h < host.size()) {
    const hal::CanFrame& a = target[t++];
    const hal::CanFrame& b = host[h++];
    if (is_torque(a)) ++c.target_frames;
    if (is_torque(b)) ++c.host_frames;
    if (is_torque(a) && is_torque(b) && a.id == b.id) {
      const float ta = torque_of(a), tb = torque_of(b);
      const double diff = std::fabs(static_cast<double>(ta) - static_cast<double>(tb));
      if (!(diff <= c.max_abs_diff_nm)) {
        c.max_abs_diff_nm = std::isnan(diff) ? INFINITY : diff;
        c.worst_index = c.compared;
      }
      if (bits_of(ta) == bits_of(tb)) ++c.bit_identical;
      ++c.compared;
    } else if (a.id == b.id && !is_torque(a)) {
      ++c.other_frames;
      if (a == b) ++c.other_identical;
    } else {
      c.max_abs_diff_nm = INFINITY;  // the two firmwares sent different frames: not comparable
      c.worst_index = c.compared;
      break;
    }
  }
  for (; t < target.size(); ++t) c.target_frames += is_torque(target[t]);
  for (; h < host.size(); ++h) c.host_frames += is_torque(host[h]);
  return c;
}

}  // namespace twip::sim
