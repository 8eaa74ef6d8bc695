// AsyncFileSink: the real-time loop's file writer. A pipe that nobody reads stands for a disk
// that has fallen behind: the writer thread blocks on it, so what the sink keeps and drops
// does not depend on timing.
#include <doctest/doctest.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "platform/linux/async_file_sink.hpp"
#include "tests/support/test_files.hpp"

using namespace twip::platform;

namespace {

std::string record(int i) {
  char buf[128];
  const int n = std::snprintf(buf, sizeof buf, "record %06d %s\n", i, std::string(80, 'x').c_str());
  return std::string(buf, static_cast<size_t>(n));
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line + "\n");
  return out;
}

}  // namespace

TEST_CASE("GIVEN kWait and a small chunk WHEN 10000 records are appended THEN the file holds every one, in order") {
  const std::string path = (twip::test::scratch("twip_async_sink") / "out.txt").string();
  {
    AsyncFileSink sink(std::fopen(path.c_str(), "wb"), AsyncFileSink::WhenBehind::kWait, 4096);
    for (int i = 0; i < 10000; ++i) {
      const std::string r = record(i);
      REQUIRE(sink.append(r.data(), r.size()));
    }
    sink.close();
    CHECK(sink.dropped_records() == 0u);
    CHECK_FALSE(sink.write_failed());
  }
  const auto lines = lines_of(twip::test::slurp(path));
  REQUIRE(lines.size() == 10000u);
  for (int i = 0; i < 10000; ++i) CHECK(lines[static_cast<size_t>(i)] == record(i));
}

TEST_CASE("GIVEN kDrop and a writer stuck on a full pipe WHEN records keep coming THEN the surplus is dropped whole "
          "and counted, and what was kept arrives intact and in order") {
  int fds[2];
  REQUIRE(pipe(fds) == 0);
  REQUIRE(fcntl(fds[1], F_SETPIPE_SZ, 4096) >= 4096);
  std::FILE* w = fdopen(fds[1], "wb");
  REQUIRE(w != nullptr);
  AsyncFileSink sink(w, AsyncFileSink::WhenBehind::kDrop, 4096);
  constexpr int kRecords = 1000;  // ~93 kB against a 4 kB pipe and two 8 kB buffers
  int kept = 0;
  for (int i = 0; i < kRecords; ++i) {
    const std::string r = record(i);
    if (sink.append(r.data(), r.size())) ++kept;
  }
  CHECK(sink.dropped_records() > 0u);
  CHECK(static_cast<uint64_t>(kept) + sink.dropped_records() == static_cast<uint64_t>(kRecords));

  // WHEN the disk catches up (the pipe is read) THEN close() writes what was kept.
  std::string received;
  std::thread reader([&] {
    char buf[4096];
    ssize_t n;
    while ((n = read(fds[0], buf, sizeof buf)) > 0) received.append(buf, static_cast<size_t>(n));
  });
  sink.close();
  reader.join();
  close(fds[0]);
  const auto lines = lines_of(received);
  REQUIRE(lines.size() == static_cast<size_t>(kept));
  int last = -1;
  for (const std::string& line : lines) {
    const int i = std::stoi(line.substr(7, 6));
    CHECK(i > last);
    CHECK(line == record(i));
    last = i;
  }
  CHECK(lines.front() == record(0));
}

TEST_CASE("GIVEN a file that refuses writes (/dev/full) WHEN the sink closes THEN it reports the failure") {
  std::FILE* f = std::fopen("/dev/full", "wb");
  REQUIRE(f != nullptr);
  AsyncFileSink sink(f, AsyncFileSink::WhenBehind::kWait, 4096);
  const std::string r = record(1);
  sink.append(r.data(), r.size());
  sink.close();
  CHECK(sink.write_failed());
}
