// The two-copy parameter store against a fake NOR flash: what boot finds, and that a power
// loss at every step of a save leaves a copy to boot from.
#include <doctest/doctest.h>

#include <array>
#include <vector>

#include "firmware/config/crc32.hpp"
#include "firmware/config/param_store.hpp"
#include "tests/config/fake_flash.hpp"

using twip::config::ParamStore;
using twip::config::SaveResult;
using twip::config::StoreSource;
using twip::test::FakeFlash;

namespace {

constexpr uint32_t kWords = 64;  // per sector: room for a 60-word payload
constexpr uint32_t kN = 6;

std::array<uint32_t, kN> blob(uint32_t generation) {
  std::array<uint32_t, kN> b{};
  for (uint32_t i = 0; i < kN; ++i) b[i] = generation * 1000u + i;
  return b;
}

// What a fresh boot loads: the generation of the blob, 0 for the defaults, -1 for a copy
// that is none of the blobs written.
int boot(const FakeFlash& flash, StoreSource* source = nullptr) {
  FakeFlash copy = flash;
  ParamStore store{copy, ParamStore::Params{}};
  std::array<uint32_t, kN> out{};
  const auto c = store.load(out.data(), kN);
  if (source) *source = c.source;
  if (c.source == StoreSource::kDefaults) return 0;
  const int gen = static_cast<int>(out[0] / 1000u);
  return (c.words == kN && out == blob(static_cast<uint32_t>(gen))) ? gen : -1;
}

}  // namespace

TEST_CASE("CRC-32 is the zlib/Ethernet CRC: check value 0xCBF43926 over \"123456789\"") {
  twip::config::Crc32 crc;
  for (char c : {'1', '2', '3', '4', '5', '6', '7', '8', '9'}) crc.add(static_cast<uint8_t>(c));
  CHECK(crc.value() == 0xCBF43926u);
}

TEST_CASE("GIVEN erased flash WHEN the board boots THEN it uses the compiled-in defaults") {
  FakeFlash flash{2, kWords};
  StoreSource source{};
  CHECK(boot(flash, &source) == 0);
  CHECK(source == StoreSource::kDefaults);
}

TEST_CASE("GIVEN saves WHEN the board boots THEN it loads the newest copy, alternating sectors") {
  FakeFlash flash{2, kWords};
  ParamStore store{flash, ParamStore::Params{}};
  StoreSource source{};
  for (uint32_t gen = 1; gen <= 5; ++gen) {
    REQUIRE(store.save(blob(gen).data(), kN) == SaveResult::kOk);
    CHECK(boot(flash, &source) == static_cast<int>(gen));
    CHECK(source == (gen % 2 == 1 ? StoreSource::kSectorA : StoreSource::kSectorB));
  }
}

TEST_CASE("GIVEN a copy of another schema or a corrupted copy WHEN loading THEN it is never used") {
  FakeFlash flash{2, kWords};
  ParamStore::Params old_layout;
  old_layout.schema = 7;
  ParamStore other{flash, old_layout};
  REQUIRE(other.save(blob(1).data(), kN) == SaveResult::kOk);
  CHECK(boot(flash) == 0);  // schema 1 finds nothing of its own

  ParamStore store{flash, ParamStore::Params{}};
  REQUIRE(store.save(blob(2).data(), kN) == SaveResult::kOk);  // sector A: schema 7's copy is not ours
  REQUIRE(store.save(blob(3).data(), kN) == SaveResult::kOk);  // sector B
  CHECK(boot(flash) == 3);
  flash.program(1, ParamStore::kHeaderWords + 2, 0);  // payload bits flip to 0 in B
  CHECK(boot(flash) == 2);                           // the older, intact copy in A

  std::array<uint32_t, 2> small{};
  CHECK(store.load(small.data(), 2).source == StoreSource::kDefaults);  // does not fit the caller
}

TEST_CASE("GIVEN a payload larger than a sector WHEN saving THEN it is refused and nothing is erased") {
  FakeFlash flash{2, kWords};
  ParamStore store{flash, ParamStore::Params{}};
  REQUIRE(store.save(blob(1).data(), kN) == SaveResult::kOk);
  std::vector<uint32_t> big(kWords - ParamStore::kHeaderWords + 1, 0u);
  const uint32_t ops = flash.operations();
  CHECK(store.save(big.data(), static_cast<uint32_t>(big.size())) == SaveResult::kTooLarge);
  CHECK(flash.operations() == ops);
  CHECK(boot(flash) == 1);
}

TEST_CASE("GIVEN a stored copy WHEN power fails at any step of the next save THEN boot finds the old or the new copy") {
  // Generation g+1 is saved over a flash holding g (and g-1 in the other sector); power
  // fails inside erase, inside each word's programming, and after the last word.
  for (uint32_t generations_before = 1; generations_before <= 2; ++generations_before) {
    FakeFlash reference{2, kWords};
    ParamStore setup{reference, ParamStore::Params{}};
    for (uint32_t g = 1; g <= generations_before; ++g) REQUIRE(setup.save(blob(g).data(), kN) == SaveResult::kOk);
    const int old_gen = static_cast<int>(generations_before);
    const int new_gen = old_gen + 1;

    FakeFlash counting = reference;
    const uint32_t before = counting.operations();
    ParamStore probe{counting, ParamStore::Params{}};
    REQUIRE(probe.save(blob(static_cast<uint32_t>(new_gen)).data(), kN) == SaveResult::kOk);
    const uint32_t save_ops = counting.operations() - before;
    REQUIRE(save_ops == 1 + ParamStore::kHeaderWords + kN);  // erase + every word once

    for (uint32_t cut = 0; cut <= save_ops; ++cut) {
      CAPTURE(generations_before);
      CAPTURE(cut);
      FakeFlash flash = reference;
      flash.cut_power_after(cut);
      ParamStore store{flash, ParamStore::Params{}};
      const SaveResult r = store.save(blob(static_cast<uint32_t>(new_gen)).data(), kN);
      const int found = boot(flash);
      if (cut < save_ops) {
        CHECK(r != SaveResult::kOk);
        CHECK(flash.powered_off());
        CHECK(found == old_gen);  // the magic is written last: an interrupted copy is never valid
      } else {
        CHECK(r == SaveResult::kOk);
        CHECK(found == new_gen);
      }
      // After power returns, the next save succeeds and wins.
      flash.power_on();
      ParamStore after{flash, ParamStore::Params{}};
      REQUIRE(after.save(blob(9).data(), kN) == SaveResult::kOk);
      CHECK(boot(flash) == 9);
    }
  }
}

TEST_CASE("GIVEN sequence numbers about to wrap WHEN saving THEN the copy after the wrap is still the newest") {
  FakeFlash flash{2, kWords};
  ParamStore store{flash, ParamStore::Params{}};
  REQUIRE(store.save(blob(1).data(), kN) == SaveResult::kOk);
  // Rewrite sector A's copy as sequence 0xFFFFFFFF (a long-lived board), CRC included.
  twip::config::Crc32 crc;
  crc.add_word(0xFFFFFFFFu);
  crc.add_word(flash.read(0, 2));
  for (uint32_t i = 0; i < kN; ++i) crc.add_word(flash.read(0, ParamStore::kHeaderWords + i));
  FakeFlash rewritten{2, kWords};
  for (uint32_t i = 0; i < kWords; ++i) {
    const uint32_t w = i == 1 ? 0xFFFFFFFFu : i == 3 ? crc.value() : flash.read(0, i);
    rewritten.program(0, i, w);
  }
  ParamStore wrapped{rewritten, ParamStore::Params{}};
  REQUIRE(wrapped.save(blob(2).data(), kN) == SaveResult::kOk);  // sequence 0 in sector B
  StoreSource source{};
  CHECK(boot(rewritten, &source) == 2);
  CHECK(source == StoreSource::kSectorB);
}

TEST_CASE("ParamStore::Params::validate names the bad field") {
  ParamStore::Params p;
  CHECK(p.validate() == nullptr);
  p.sector_b = p.sector_a;
  CHECK(p.validate() == doctest::String("sector_b"));
  p = {};
  p.schema = 0;
  CHECK(p.validate() == doctest::String("schema"));
}
