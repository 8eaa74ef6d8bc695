#include "platform/linux/can_bus_url.hpp"

#include <charconv>
#include <stdexcept>

#include "platform/linux/socketcan_can_bus.hpp"

namespace twip::platform {
namespace {

[[noreturn]] void fail(std::string_view url, const std::string& why) {
  throw std::invalid_argument("bad CAN bus '" + std::string(url) + "': " + why +
                              " (expected socketcan:IFNAME, udp:HOST:PORT[,peer=HOST:PORT], slcan:DEVICE[,bitrate=BPS] or loopback[:NAME])");
}

UdpEndpoint parse_endpoint(std::string_view url, std::string_view text, const char* role) {
  const size_t colon = text.rfind(':');
  if (colon == std::string_view::npos || colon == 0) fail(url, std::string(role) + " must be HOST:PORT");
  const std::string_view port_text = text.substr(colon + 1);
  unsigned port = 0;
  const auto [end, ec] = std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  if (port_text.empty() || ec != std::errc{} || end != port_text.data() + port_text.size()) {
    fail(url, std::string(role) + " port '" + std::string(port_text) + "' is not a number");
  }
  if (port > 65535) fail(url, std::string(role) + " port " + std::string(port_text) + " is out of range 0-65535");
  return UdpEndpoint{std::string(text.substr(0, colon)), static_cast<uint16_t>(port)};
}

}  // namespace

CanBusUrl parse_can_bus_url(std::string_view url) {
  CanBusUrl out;
  const size_t colon = url.find(':');
  const std::string_view scheme = url.substr(0, colon);
  const std::string_view rest = colon == std::string_view::npos ? std::string_view{} : url.substr(colon + 1);
  if (scheme == "socketcan") {
    if (rest.empty()) fail(url, "missing interface name");
    out.kind = CanBusUrl::Kind::kSocketCan;
    out.ifname = std::string(rest);
    return out;
  }
  if (scheme == "slcan") {
    out.kind = CanBusUrl::Kind::kSlcan;
    const size_t comma = rest.find(',');
    out.slcan.device = std::string(rest.substr(0, comma));
    if (out.slcan.device.empty()) fail(url, "missing serial device");
    if (comma != std::string_view::npos) {
      const std::string_view option = rest.substr(comma + 1);
      constexpr std::string_view kKey = "bitrate=";
      if (option.substr(0, kKey.size()) != kKey) fail(url, "unknown option '" + std::string(option) + "'");
      const std::string_view text = option.substr(kKey.size());
      uint32_t bitrate = 0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), bitrate);
      if (text.empty() || ec != std::errc{} || end != text.data() + text.size())
        fail(url, "bitrate '" + std::string(text) + "' is not a number");
      if (slcan::bitrate_code(bitrate) == 0)
        fail(url, "bitrate " + std::string(text) + " has no SLCAN code (10000, 20000, 50000, 100000, 125000, "
                  "250000, 500000, 800000 or 1000000)");
      out.slcan.bitrate = bitrate;
    }
    return out;
  }
  if (scheme == "loopback") {
    out.kind = CanBusUrl::Kind::kLoopback;
    out.loopback_name = rest.empty() ? "loopback" : std::string(rest);
    return out;
  }
  if (scheme != "udp") fail(url, "unknown backend '" + std::string(scheme) + "'");
  out.kind = CanBusUrl::Kind::kUdp;
  const size_t comma = rest.find(',');
  out.udp.local = parse_endpoint(url, rest.substr(0, comma), "local");
  if (comma != std::string_view::npos) {
    const std::string_view option = rest.substr(comma + 1);
    const std::string_view key = option.substr(0, option.find('='));
    if (key != "peer" || option.size() == key.size()) {
      fail(url, "unknown option '" + std::string(option) + "'");
    }
    out.udp.peer = parse_endpoint(url, option.substr(key.size() + 1), "peer");
    if (out.udp.peer->port == 0) fail(url, "peer port must not be 0");
  }
  return out;
}

std::unique_ptr<CanBackend> open_can_bus(std::string_view url, LoopbackHub* hub) {
  const CanBusUrl parsed = parse_can_bus_url(url);
  switch (parsed.kind) {
    case CanBusUrl::Kind::kSocketCan: return std::make_unique<SocketCanBus>(parsed.ifname);
    case CanBusUrl::Kind::kUdp: return std::make_unique<UdpCanBus>(parsed.udp);
    case CanBusUrl::Kind::kSlcan: return std::make_unique<SlcanSerialBus>(parsed.slcan);
    case CanBusUrl::Kind::kLoopback:
      if (hub == nullptr) fail(url, "loopback works only inside one process (no hub given)");
      return hub->connect(parsed.loopback_name);
  }
  fail(url, "unknown backend");
}

}  // namespace twip::platform
