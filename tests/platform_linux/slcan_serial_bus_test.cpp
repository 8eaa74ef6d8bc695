// The slcan: backend against a pseudo-terminal playing the USB-CAN adapter: the test holds
// the pty's master side, the backend opens the slave as it would /dev/ttyACM0.
#include <doctest/doctest.h>

#include <cerrno>
#include <cstdlib>
#include <fcntl.h>
#include <memory>
#include <poll.h>
#include <string>
#include <unistd.h>

#include "platform/linux/can_bus_url.hpp"
#include "platform/linux/slcan_serial_bus.hpp"

using namespace twip;
using namespace twip::platform;

namespace {

// The adapter's end of a pty: what the backend wrote, and bytes to send it.
struct FakeAdapter {
  int master = -1;
  std::string slave;
  FakeAdapter() {
    master = posix_openpt(O_RDWR | O_NOCTTY);
    REQUIRE(master >= 0);
    REQUIRE(grantpt(master) == 0);
    REQUIRE(unlockpt(master) == 0);
    slave = ptsname(master);
  }
  ~FakeAdapter() {
    if (master >= 0) close(master);
  }
  // Reads until `n` bytes came or 1 s passed.
  std::string read_exactly(size_t n) {
    std::string got;
    while (got.size() < n) {
      pollfd pfd{master, POLLIN, 0};
      if (poll(&pfd, 1, 1000) <= 0) break;
      char buf[256];
      const ssize_t k = read(master, buf, std::min(sizeof buf, n - got.size()));
      if (k <= 0) break;
      got.append(buf, static_cast<size_t>(k));
    }
    return got;
  }
  void write_text(const std::string& s) { REQUIRE(write(master, s.data(), s.size()) == static_cast<ssize_t>(s.size())); }
  void hang_up() {
    close(master);
    master = -1;
  }
};

}  // namespace

TEST_CASE("GIVEN a pty playing an adapter WHEN the slcan: backend opens THEN it sends C, S<n>, O; and C when it goes") {
  FakeAdapter adapter;
  {
    auto bus = open_can_bus("slcan:" + adapter.slave + ",bitrate=500000");
    CHECK(adapter.read_exactly(7) == "C\rS6\rO\r");
    CHECK(bus->describe() == "slcan:" + adapter.slave + " at 500000 bit/s");
  }
  CHECK(adapter.read_exactly(2) == "C\r");
}

TEST_CASE("GIVEN an open slcan: backend WHEN frames, timestamps, replies and status lines arrive THEN it yields the frames and sends its own as lines") {
  FakeAdapter adapter;
  SlcanSerialBus bus(SlcanSerialParams{adapter.slave, 1000000});
  REQUIRE(adapter.read_exactly(7) == "C\rS8\rO\r");
  // the adapter's replies to C/S/O, its version, a timestamped frame (Z1), a BEL-ended one
  adapter.write_text("\r\r\rV1013\rt02940000C03F1F40\rz\r\rT1FFFFFFF8AABBCCDDEEFF0011EA5F\rt0221AA\a");
  hal::CanFrame f;
  REQUIRE(bus.receive(f, 1000000) == hal::CanResult::kOk);
  CHECK(f.id == 0x029);
  CHECK(f.dlc == 4);
  CHECK(f.data[3] == 0x3F);
  REQUIRE(bus.receive(f, 1000000) == hal::CanResult::kOk);
  CHECK(f.extended);
  CHECK(f.id == 0x1FFFFFFF);
  CHECK(f.data[7] == 0x11);
  REQUIRE(bus.receive(f, 1000000) == hal::CanResult::kOk);
  CHECK(f.id == 0x022);
  CHECK(f.data[0] == 0xAA);
  CHECK(bus.receive(f, 20000) == hal::CanResult::kTimeout);
  CHECK(bus.error_status().rx_dropped == 0);

  hal::CanFrame out;
  out.id = 0x02E;
  out.dlc = 8;
  out.data = {0x00, 0x00, 0x20, 0x40, 0, 0, 0, 0};
  CHECK(bus.send(out) == hal::CanResult::kOk);
  CHECK(adapter.read_exactly(22) == "t02E80000204000000000\r");

  WHEN("the adapter sends a line that does not decode") {
    adapter.write_text("t02E4GG\r");
    CHECK(bus.receive(f, 20000) == hal::CanResult::kTimeout);
    THEN("it is counted as dropped") { CHECK(bus.error_status().rx_dropped == 1); }
  }
}

TEST_CASE("GIVEN an open slcan: backend WHEN the adapter goes away THEN receive and send report a bus error") {
  FakeAdapter adapter;
  SlcanSerialBus bus(SlcanSerialParams{adapter.slave, 1000000});
  adapter.hang_up();
  hal::CanFrame f;
  CHECK(bus.receive(f, 50000) == hal::CanResult::kError);
  CHECK(bus.send(f) == hal::CanResult::kError);
}

TEST_CASE("a missing device or a regular file is a one-line error") {
  CHECK_THROWS_WITH_AS(SlcanSerialBus(SlcanSerialParams{"/dev/twip-no-such-tty", 1000000}),
                       "SLCAN: cannot open '/dev/twip-no-such-tty': No such file or directory", std::runtime_error);
  CHECK_THROWS_WITH_AS(SlcanSerialBus(SlcanSerialParams{"/dev/null", 1000000}),
                       "SLCAN: '/dev/null' is not a serial device: Inappropriate ioctl for device", std::runtime_error);
}
