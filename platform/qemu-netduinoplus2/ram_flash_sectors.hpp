#pragma once
// RamFlashSectors: the parameter store's flash in RAM for the PIL image. QEMU's netduinoplus2
// model maps the STM32F405's flash as ROM and implements no flash controller (no erase, no
// programming), so the image keeps its store in a static array with NOR semantics (erase to
// all ones, programming ANDs a word in): a saved set lasts until the image stops.

#include <array>
#include <cstdint>

#include "hal/flash_sectors.hpp"

namespace twip::qemu {

template <uint32_t Sectors, uint32_t Words>
class RamFlashSectors final : public hal::FlashSectors {
 public:
  RamFlashSectors() { mem_.fill(~0u); }

  uint32_t sector_words() const override { return Words; }
  bool erase(uint32_t sector) override {
    if (sector >= Sectors) return false;
    for (uint32_t i = 0; i < Words; ++i) mem_[sector * Words + i] = ~0u;
    return true;
  }
  bool program(uint32_t sector, uint32_t index, uint32_t word) override {
    if (sector >= Sectors || index >= Words) return false;
    mem_[sector * Words + index] &= word;
    return true;
  }
  uint32_t read(uint32_t sector, uint32_t index) const override {
    return sector < Sectors && index < Words ? mem_[sector * Words + index] : ~0u;
  }

 private:
  std::array<uint32_t, Sectors * Words> mem_{};
};

}  // namespace twip::qemu
