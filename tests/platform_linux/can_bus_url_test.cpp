#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

#include "platform/linux/can_bus_url.hpp"

using namespace twip::platform;

TEST_CASE("the bus flag names the backend and its endpoints") {
  SUBCASE("udp without a peer") {
    const CanBusUrl u = parse_can_bus_url("udp:127.0.0.1:5000");
    CHECK(u.kind == CanBusUrl::Kind::kUdp);
    CHECK(u.udp.local.host == "127.0.0.1");
    CHECK(u.udp.local.port == 5000);
    CHECK_FALSE(u.udp.peer.has_value());
  }
  SUBCASE("udp with a peer") {
    const CanBusUrl u = parse_can_bus_url("udp:0.0.0.0:20000,peer=192.168.1.2:20001");
    REQUIRE(u.udp.peer.has_value());
    CHECK(u.udp.peer->host == "192.168.1.2");
    CHECK(u.udp.peer->port == 20001);
  }
  SUBCASE("socketcan") {
    const CanBusUrl u = parse_can_bus_url("socketcan:vcan0");
    CHECK(u.kind == CanBusUrl::Kind::kSocketCan);
    CHECK(u.ifname == "vcan0");
  }
  SUBCASE("slcan, with and without a bit rate") {
    const CanBusUrl u = parse_can_bus_url("slcan:/dev/ttyACM0");
    CHECK(u.kind == CanBusUrl::Kind::kSlcan);
    CHECK(u.slcan.device == "/dev/ttyACM0");
    CHECK(u.slcan.bitrate == 1000000u);
    CHECK(parse_can_bus_url("slcan:/dev/ttyUSB1,bitrate=250000").slcan.bitrate == 250000u);
  }
  SUBCASE("loopback") {
    CHECK(parse_can_bus_url("loopback").kind == CanBusUrl::Kind::kLoopback);
    CHECK(parse_can_bus_url("loopback:plant").loopback_name == "plant");
  }
}

TEST_CASE("a bad bus flag is one line that quotes it and says what is wrong") {
  const auto message = [](const char* url) {
    try {
      parse_can_bus_url(url);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  for (const char* bad : {"", "tcp:host:1", "udp:127.0.0.1", "udp:127.0.0.1:99999", "udp:h:12a",
                          "udp:h:1,foo=bar", "udp:h:1,peer=h:0", "udp::5", "socketcan:", "slcan:",
                          "slcan:/dev/ttyACM0,bitrate=", "slcan:/dev/ttyACM0,bitrate=12x",
                          "slcan:/dev/ttyACM0,bitrate=300000", "slcan:/dev/ttyACM0,speed=1"}) {
    CAPTURE(bad);
    const std::string m = message(bad);
    CHECK(m != "accepted");
    CHECK(m.find('\n') == std::string::npos);
    CHECK(m.find(std::string("'") + bad + "'") != std::string::npos);
  }
  CHECK(message("udp:127.0.0.1:99999").find("out of range") != std::string::npos);
  CHECK(message("tcp:host:1").find("unknown backend 'tcp'") != std::string::npos);
  CHECK(message("slcan:/dev/ttyACM0,bitrate=300000").find("has no SLCAN code") != std::string::npos);
}

TEST_CASE("open_can_bus makes a loopback port only when given a hub") {
  CHECK_THROWS_AS(open_can_bus("loopback"), std::invalid_argument);
  LoopbackHub hub;
  const auto a = open_can_bus("loopback:a", &hub);
  const auto b = open_can_bus("loopback:b", &hub);
  CHECK(a->describe() == "loopback:a");
  twip::hal::CanFrame f;
  f.id = 0x123;
  f.dlc = 1;
  f.data[0] = 9;
  REQUIRE(a->send(f) == twip::hal::CanResult::kOk);
  twip::hal::CanFrame got;
  REQUIRE(b->receive(got, 0) == twip::hal::CanResult::kOk);
  CHECK(got == f);
}

TEST_CASE("open_can_bus reports an unresolvable udp host in one line") {
  try {
    open_can_bus("udp:no-such-host.invalid:5000");
    FAIL("opened a bus on an unresolvable host");
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    CHECK(m.find("cannot resolve local host 'no-such-host.invalid'") != std::string::npos);
    CHECK(m.find('\n') == std::string::npos);
  }
}
