#pragma once
// Erasable, word-programmable non-volatile memory in sectors (NOR flash semantics: erase
// sets every bit of a sector to 1, programming a word can only clear bits). The parameter
// store (firmware/config/param_store.hpp) is written against this, so the board's flash
// driver and the host tests' fake flash are interchangeable.

#include <cstdint>

namespace twip::hal {

class FlashSectors {
 public:
  // Words in each sector (all sectors the store uses have the same size).
  virtual uint32_t sector_words() const = 0;
  // Erases `sector` (every word reads 0xFFFFFFFF afterwards); false on a device error.
  virtual bool erase(uint32_t sector) = 0;
  // Programs one word at `index` of `sector`; false on a device error.
  virtual bool program(uint32_t sector, uint32_t index, uint32_t word) = 0;
  virtual uint32_t read(uint32_t sector, uint32_t index) const = 0;

 protected:
  ~FlashSectors() = default;
};

}  // namespace twip::hal
