#pragma once
// The parameter store's flash with the independent watchdog lengthened around each sector
// erase. Erasing one of the board's 128 KiB sectors stalls every flash fetch for 1-2 s (up to
// 4 s, DS8626 table 42), far past the 20 ms the loop's dog allows; the IWDG's prescaler and
// reload may be rewritten while it runs (RM0090 19.3.2, 19.4.2-3), so each erase runs under
// `erase_timeout_ms` and the loop's `run_timeout_ms` is set again (and the dog fed) as soon as
// it ends. Programming a word takes 16-100 us: a whole copy (the table's rows and the store's
// header) fits the loop's timeout.
//
//   WatchdogStretchedFlash flash{internal_flash, iwdg, {20, 6000}};
//   config::ParamStore store{flash, ...};   // a save's erase can no longer reset the board
//
// Templated on the flash and the watchdog so that the board's calls into InternalFlash and
// Iwdg (both final) are direct: the image's stack check resolves every call through a
// pointer to each class it names, so a wrapper calling its device through hal::FlashSectors&
// would read as recursing into itself. Host tests use WatchdogStretchedFlashT<Fake, Iwdg>.

#include <cstdint>

#include "hal/flash_sectors.hpp"
#include "platform/stm32f4/internal_flash.hpp"
#include "platform/stm32f4/iwdg.hpp"

namespace twip::stm32f4 {

template <typename Flash, typename Watchdog>
class WatchdogStretchedFlashT final : public hal::FlashSectors {
 public:
  struct Params {
    uint32_t run_timeout_ms = 20;      // ms, the loop's timeout, restored after each erase
    uint32_t erase_timeout_ms = 6000;  // ms, during an erase: the 4 s worst case and a margin
  };

  WatchdogStretchedFlashT(Flash& flash, Watchdog& watchdog, const Params& params)
      : flash_(flash), watchdog_(watchdog), p_(params) {}

  uint32_t sector_words() const override { return flash_.sector_words(); }
  // False, erasing nothing, if the watchdog could not be lengthened; false if the erase failed
  // or the loop's timeout could not be set again (the store then keeps its previous copy).
  bool erase(uint32_t sector) override {
    if (!watchdog_.start(p_.erase_timeout_ms)) {
      watchdog_.start(p_.run_timeout_ms);
      return false;
    }
    const bool erased = flash_.erase(sector);
    const bool restored = watchdog_.start(p_.run_timeout_ms);
    return erased && restored;
  }
  bool program(uint32_t sector, uint32_t index, uint32_t word) override {
    return flash_.program(sector, index, word);
  }
  uint32_t read(uint32_t sector, uint32_t index) const override { return flash_.read(sector, index); }

 private:
  Flash& flash_;
  Watchdog& watchdog_;
  Params p_;
};

// The board's: the STM32F407's own flash under its independent watchdog.
using WatchdogStretchedFlash = WatchdogStretchedFlashT<InternalFlash, Iwdg>;

}  // namespace twip::stm32f4
