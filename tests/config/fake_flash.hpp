#pragma once
// NOR flash in RAM for the parameter store's tests: erase sets a sector to all ones,
// programming can only clear bits (as on the STM32F4, programming a word that is not erased
// ANDs it in), and power can be cut after a given number of operations. The operation the
// cut falls into is torn: an erase leaves the sector's first half erased and the rest as it
// was, a program clears only some of the bits it should. After the cut every operation
// fails and changes nothing, until power_on().

#include <cstdint>
#include <vector>

#include "hal/flash_sectors.hpp"

namespace twip::test {

class FakeFlash final : public hal::FlashSectors {
 public:
  FakeFlash(uint32_t sectors, uint32_t words) : words_(words), mem_(sectors, std::vector<uint32_t>(words, ~0u)) {}

  uint32_t sector_words() const override { return words_; }

  bool erase(uint32_t sector) override {
    if (!step()) return false;
    if (tearing_) {
      for (uint32_t i = 0; i < words_ / 2; ++i) mem_[sector][i] = ~0u;
      return cut();
    }
    for (uint32_t& w : mem_[sector]) w = ~0u;
    return true;
  }

  bool program(uint32_t sector, uint32_t index, uint32_t word) override {
    if (!step()) return false;
    if (tearing_) {
      mem_[sector][index] &= word | 0x5A5A5A5Au;  // some of the bits to clear stay set
      return cut();
    }
    mem_[sector][index] &= word;
    return true;
  }

  uint32_t read(uint32_t sector, uint32_t index) const override { return mem_[sector][index]; }

  // Power fails during operation number `ops` (0 = the first) from now.
  void cut_power_after(uint32_t ops) {
    budget_ = ops;
    armed_ = true;
  }
  void power_on() {
    armed_ = false;
    off_ = false;
    tearing_ = false;
  }
  bool powered_off() const { return off_; }
  uint32_t operations() const { return ops_; }

 private:
  bool step() {
    if (off_) return false;
    ++ops_;
    if (armed_ && budget_-- == 0) tearing_ = true;
    return true;
  }
  bool cut() {
    tearing_ = false;
    off_ = true;
    return false;
  }

  uint32_t words_;
  std::vector<std::vector<uint32_t>> mem_;
  uint32_t ops_ = 0;
  uint32_t budget_ = 0;
  bool armed_ = false;
  bool tearing_ = false;
  bool off_ = false;
};

}  // namespace twip::test
