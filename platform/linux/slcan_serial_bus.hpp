#pragma once
// A host CAN backend on a USB-CAN adapter that speaks SLCAN over a serial device
// (/dev/ttyACM0, /dev/ttyUSB0): no SocketCAN, no slcand. The tty is put in raw mode with
// termios; the channel is opened as Linux's slcan opens it (C, S<n>, O) and closed (C) when
// the backend goes. Framing, timestamps, status lines and BEL are SlcanCanBus's
// (platform/stm32f4/slcan_can_bus.hpp), the board's own SLCAN code.

#include <cstdint>
#include <string>

#include "hal/clock.hpp"
#include "platform/linux/can_backend.hpp"
#include "platform/stm32f4/slcan_can_bus.hpp"

namespace twip::platform {

struct SlcanSerialParams {
  std::string device;          // the adapter's tty, e.g. /dev/ttyACM0
  uint32_t bitrate = 1000000;  // bit/s on the CAN side: one of SLCAN's S0..S8 rates
};

class SlcanSerialBus final : public CanBackend {
 public:
  // Opens and configures the tty and opens the channel; throws std::runtime_error with one
  // line naming the device and the reason (std::invalid_argument for a rate with no S code).
  explicit SlcanSerialBus(const SlcanSerialParams& params);
  ~SlcanSerialBus() override;
  SlcanSerialBus(const SlcanSerialBus&) = delete;
  SlcanSerialBus& operator=(const SlcanSerialBus&) = delete;

  hal::CanResult send(const hal::CanFrame& frame) override;
  // kError once the device is gone (the adapter unplugged): every later call too.
  hal::CanResult receive(hal::CanFrame& frame, uint32_t timeout_us) override;
  hal::CanErrorStatus error_status() const override { return bus_.error_status(); }
  std::string describe() const override;

  // The byte port SlcanCanBus drives: non-blocking reads through a small buffer, writes
  // that wait (bounded) for the tty to drain.
  class Port {
   public:
    explicit Port(int fd) : fd_(fd) {}
    size_t write(const char* bytes, size_t n);
    bool read_byte(uint8_t& byte);
    void idle();
    bool gone() const { return gone_; }

   private:
    int fd_;
    uint8_t buf_[256] = {};
    size_t pos_ = 0;
    size_t len_ = 0;
    bool gone_ = false;
  };

 private:
  struct SteadyClock final : hal::Clock {
    uint64_t now_ns() const override;
  };

  SlcanSerialParams params_;
  int fd_ = -1;
  Port port_;
  SteadyClock clock_;
  stm32f4::SlcanCanBus<Port> bus_;
};

}  // namespace twip::platform
