// The flash driver's register protocol (RM0090 3.5-3.6) on a fake register block, and the
// parameter store running on it. Plain memory stands in for both the registers (so status
// bits the hardware would clear stay as the test sets them) and the flash array.
#include <doctest/doctest.h>

#include <array>

#include "firmware/config/param_store.hpp"
#include "platform/stm32f4/internal_flash.hpp"

using namespace twip::stm32f4;

namespace {

struct Fixture {
  FlashRegs regs{};
  std::array<uint32_t, 2 * 64> memory{};
  InternalFlash::Params params() const {
    InternalFlash::Params p;
    p.sector_words = 64;
    p.polls = 100;
    return p;
  }
  InternalFlash flash{regs, memory.data(), params()};
};

}  // namespace

TEST_CASE("GIVEN a locked controller WHEN a sector is erased THEN the keys are written and SER, SNB, PSIZE x32 and STRT set") {
  Fixture f;
  f.regs.CR = flash::kCrLock;
  CHECK_FALSE(f.flash.erase(1));  // the fake never clears LOCK: a refused unlock is a failure
  CHECK(f.regs.KEYR == flash::kKey2);

  f.regs.CR = 0;  // as the hardware leaves it after the two keys
  REQUIRE(f.flash.erase(1));
  CHECK(f.regs.CR == (flash::kCrPsizeX32 | flash::kCrSer | (11u << flash::kCrSnbShift) | flash::kCrStrt));
  f.flash.lock();
  CHECK((f.regs.CR & flash::kCrLock) != 0);
}

TEST_CASE("GIVEN an unlocked controller WHEN a word is programmed THEN PG and PSIZE x32 are set and the word written") {
  Fixture f;
  REQUIRE(f.flash.program(1, 3, 0x12345678u));
  CHECK(f.regs.CR == (flash::kCrPsizeX32 | flash::kCrPg));
  CHECK(f.memory[64 + 3] == 0x12345678u);
  CHECK(f.flash.read(1, 3) == 0x12345678u);
  CHECK_FALSE(f.flash.program(2, 0, 1u));   // no such store sector
  CHECK_FALSE(f.flash.program(0, 64, 1u));  // past the sector
}

TEST_CASE("GIVEN the controller reports a programming error WHEN programming THEN it fails and names the error") {
  Fixture f;
  f.regs.SR = flash::kSrPgserr;  // left set: the fake cannot clear it
  CHECK_FALSE(f.flash.program(0, 0, 1u));
  CHECK(f.flash.last_error() == flash::kSrPgserr);
}

TEST_CASE("GIVEN a controller stuck busy WHEN erasing THEN the poll bound ends the wait with a failure") {
  Fixture f;
  f.regs.SR = flash::kSrBsy;
  CHECK_FALSE(f.flash.erase(0));
}

TEST_CASE("GIVEN the board's flash driver WHEN the parameter store saves and loads THEN the copy round-trips") {
  Fixture f;
  f.memory.fill(~0u);  // erased (the fake's erase does not touch memory: the hardware would)
  twip::config::ParamStore store{f.flash, twip::config::ParamStore::Params{}};
  const std::array<uint32_t, 3> words{7u, 8u, 9u};
  REQUIRE(store.save(words.data(), 3) == twip::config::SaveResult::kOk);
  std::array<uint32_t, 3> out{};
  const auto c = store.load(out.data(), 3);
  CHECK(c.source == twip::config::StoreSource::kSectorA);
  CHECK(out == words);
}
