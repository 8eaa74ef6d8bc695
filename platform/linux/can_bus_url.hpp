#pragma once
// The `--bus` flag: which CAN backend to open, as a URL-like string.
//   socketcan:IFNAME                   raw SocketCAN on IFNAME (can0, vcan0)
//   udp:HOST:PORT[,peer=HOST:PORT]     cannelloni v2 over UDP, bound to HOST:PORT
//   slcan:DEVICE[,bitrate=BPS]         a USB-CAN adapter speaking SLCAN on a tty (default 1000000)
//   loopback[:NAME]                    an in-process bus (needs the caller's LoopbackHub)
// A bad string throws std::invalid_argument with one line naming the string and the fault.

#include <memory>
#include <string>
#include <string_view>

#include "platform/linux/can_backend.hpp"
#include "platform/linux/loopback_can_bus.hpp"
#include "platform/linux/slcan_serial_bus.hpp"
#include "platform/linux/udp_can_bus.hpp"

namespace twip::platform {

struct CanBusUrl {
  enum class Kind { kSocketCan, kUdp, kLoopback, kSlcan };
  Kind kind = Kind::kLoopback;
  std::string ifname;         // kSocketCan
  UdpCanParams udp;           // kUdp
  std::string loopback_name;  // kLoopback
  SlcanSerialParams slcan;    // kSlcan
};

CanBusUrl parse_can_bus_url(std::string_view url);

// Opens the backend; `hub` is required for loopback. Errors from the backend itself
// (std::runtime_error, SocketCanUnavailable) pass through with their one-line message.
std::unique_ptr<CanBackend> open_can_bus(std::string_view url, LoopbackHub* hub = nullptr);

}  // namespace twip::platform
