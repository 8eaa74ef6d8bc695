#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "platform/stm32f4/slcan_line_reader.hpp"

using namespace twip::slcan;

namespace {

std::vector<std::string> lines_of(LineReader& reader, const std::string& stream) {
  std::vector<std::string> lines;
  for (char c : stream) {
    if (reader.push(static_cast<uint8_t>(c))) lines.emplace_back(reader.line(), reader.size());
  }
  return lines;
}

}  // namespace

TEST_CASE("the SLCAN line reader cuts a byte stream at CR") {
  LineReader reader;
  GIVEN("two frames, the second after a CR LF, and an empty line") {
    const auto lines = lines_of(reader, "t1230\r\nt4563112233\r\r");
    THEN("it yields each line without its terminator, and the empty one") {
      REQUIRE(lines.size() == 3);
      CHECK(lines[0] == "t1230");
      CHECK(lines[1] == "t4563112233");
      CHECK(lines[2].empty());
      CHECK(reader.dropped() == 0);
    }
  }
  GIVEN("a line that is only half received") {
    const auto lines = lines_of(reader, "t12");
    THEN("nothing is yielded yet, and the rest completes it") {
      CHECK(lines.empty());
      const auto rest = lines_of(reader, "30\r");
      REQUIRE(rest.size() == 1);
      CHECK(rest[0] == "t1230");
    }
  }
}

TEST_CASE("the SLCAN line reader ends a line on BEL as on CR, as Linux's slcan driver does") {
  LineReader reader;
  // a BEL alone is the adapter's error reply; after a partial line it ends that line
  const auto lines = lines_of(reader, "\at1230\at4561AA\r");
  REQUIRE(lines.size() == 3);
  CHECK(lines[0] == "\a");
  CHECK(lines[1] == "t1230");
  CHECK(lines[2] == "t4561AA");
  CHECK(reader.dropped() == 0);
}

TEST_CASE("the SLCAN line reader holds the longest line: a timestamped 8-byte extended frame") {
  LineReader reader;
  const auto lines = lines_of(reader, "T1FFFFFFF8AABBCCDDEEFF0011EA5F\r");
  REQUIRE(lines.size() == 1);
  CHECK(lines[0].size() == 30);
  CHECK(reader.dropped() == 0);
}

TEST_CASE("the SLCAN line reader drops an overlong line and resynchronises on the next CR") {
  LineReader reader;
  GIVEN("a stream that lost a CR, so two frames run together past the longest SLCAN line") {
    const auto lines = lines_of(reader, "T1FFFFFFF8AABBCCDDEEFF0011t1230\rt4560\r");
    THEN("the run-together line is dropped and counted, the next one comes through") {
      REQUIRE(lines.size() == 1);
      CHECK(lines[0] == "t4560");
      CHECK(reader.dropped() == 1);
    }
  }
  GIVEN("the longest valid line, 26 characters") {
    const auto lines = lines_of(reader, "T1FFFFFFF8AABBCCDDEEFF0011\r");
    THEN("it fits") {
      REQUIRE(lines.size() == 1);
      CHECK(lines[0].size() == 26);
      CHECK(reader.dropped() == 0);
    }
  }
}
