// The board's parameter flash with the watchdog lengthened around each erase
// (platform/stm32f4/watchdog_stretched_flash.hpp), over the IWDG driver on a fake register
// block and a flash that notes the watchdog's prescaler and reload at each erase and program.
#include <doctest/doctest.h>

#include <array>

#include "firmware/config/param_store.hpp"
#include "platform/stm32f4/board_config.hpp"
#include "platform/stm32f4/iwdg.hpp"
#include "platform/stm32f4/watchdog_stretched_flash.hpp"

using namespace twip;
using namespace twip::stm32f4;

namespace {

// Two 16-word sectors with NOR semantics; each erase and program notes the dog's PR and RLR.
class WatchedFlash final : public hal::FlashSectors {
 public:
  explicit WatchedFlash(const IwdgRegs& dog) : dog_(dog) { mem_.fill(~0u); }
  uint32_t sector_words() const override { return 16; }
  bool erase(uint32_t sector) override {
    erase_pr = dog_.PR;
    erase_rlr = dog_.RLR;
    ++erases;
    for (uint32_t i = 0; i < 16; ++i) mem_[sector * 16 + i] = ~0u;
    return erase_ok;
  }
  bool program(uint32_t sector, uint32_t index, uint32_t word) override {
    if (dog_.PR != loop.pr || dog_.RLR != loop.rlr) ++programs_not_under_loop_timeout;
    mem_[sector * 16 + index] &= word;
    return true;
  }
  uint32_t read(uint32_t sector, uint32_t index) const override { return mem_[sector * 16 + index]; }

  const IwdgSetup loop = compute_iwdg_setup(board::kWatchdogTimeoutMs);
  uint32_t erase_pr = 0, erase_rlr = 0, erases = 0, programs_not_under_loop_timeout = 0;
  bool erase_ok = true;

 private:
  const IwdgRegs& dog_;
  std::array<uint32_t, 32> mem_{};
};

struct Fixture {
  IwdgRegs dog{};
  Iwdg iwdg{dog};
  WatchedFlash device{dog};
  WatchdogStretchedFlashT<WatchedFlash, Iwdg> flash{device, iwdg,
                                                    {board::kWatchdogTimeoutMs, board::kEraseWatchdogTimeoutMs}};
};

}  // namespace

TEST_CASE("GIVEN the board's erase timeout WHEN set up at the fastest LSI THEN it outlasts the 4 s worst-case sector erase") {
  const IwdgSetup s = compute_iwdg_setup(board::kEraseWatchdogTimeoutMs);
  REQUIRE(s.valid);
  const double shortest_s = static_cast<double>(s.rlr + 1) * static_cast<double>(4u << s.pr) / kLsiMaxHz;
  CHECK(shortest_s > 4.0);
  CHECK(shortest_s <= board::kEraseWatchdogTimeoutMs / 1000.0);
}

TEST_CASE("GIVEN the loop's 20 ms watchdog WHEN a sector is erased THEN the erase runs under the long timeout and the loop's is set again after") {
  Fixture f;
  REQUIRE(f.iwdg.start(board::kWatchdogTimeoutMs));
  const IwdgSetup stretched = compute_iwdg_setup(board::kEraseWatchdogTimeoutMs);
  REQUIRE(f.flash.erase(1));
  CHECK(f.device.erases == 1u);
  CHECK(f.device.erase_pr == stretched.pr);
  CHECK(f.device.erase_rlr == stretched.rlr);
  CHECK(f.dog.PR == f.device.loop.pr);
  CHECK(f.dog.RLR == f.device.loop.rlr);
  CHECK(f.dog.KR == iwdg::kKeyReload);  // and fed
  CHECK(stretched.pr != f.device.loop.pr);
}

TEST_CASE("GIVEN the parameter store on the stretched flash WHEN it saves THEN only the erase ran under the long timeout and the copy loads") {
  Fixture f;
  REQUIRE(f.iwdg.start(board::kWatchdogTimeoutMs));
  config::ParamStore store{f.flash, config::ParamStore::Params{}};
  const std::array<uint32_t, 3> words{1u, 2u, 3u};
  REQUIRE(store.save(words.data(), 3) == config::SaveResult::kOk);
  CHECK(f.device.erases == 1u);
  CHECK(f.device.erase_pr == compute_iwdg_setup(board::kEraseWatchdogTimeoutMs).pr);
  CHECK(f.device.programs_not_under_loop_timeout == 0u);
  std::array<uint32_t, 3> out{};
  CHECK(store.load(out.data(), 3).source == config::StoreSource::kSectorA);
  CHECK(out == words);
}

TEST_CASE("GIVEN a failing erase WHEN erased THEN it fails and the loop's timeout is set again") {
  Fixture f;
  REQUIRE(f.iwdg.start(board::kWatchdogTimeoutMs));
  f.device.erase_ok = false;
  CHECK_FALSE(f.flash.erase(0));
  CHECK(f.dog.PR == f.device.loop.pr);
  CHECK(f.dog.RLR == f.device.loop.rlr);
}

TEST_CASE("GIVEN a watchdog whose update never completes WHEN erased THEN nothing is erased and the erase fails") {
  Fixture f;
  f.dog.SR = iwdg::kSrBusy;  // left set: the fake never finishes an update
  CHECK_FALSE(f.flash.erase(0));
  CHECK(f.device.erases == 0u);
}
