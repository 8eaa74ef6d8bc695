#pragma once
// The STM32F407's own flash as hal::FlashSectors for the parameter store (RM0090 3.5-3.6):
// sector erase and 32-bit programming (PSIZE x32, valid at 2.7-3.6 V), each bounded by a
// poll count. The two sectors the board gives the store are 10 and 11 (128 KiB each at
// 0x080C0000 and 0x080E0000, outside the image's 96 KiB budget).
//
// Erasing a 128 KiB sector takes 1-2 s typically (up to 4 s, DS8626 table 42) and stalls
// every flash read, code fetches included: the store may only be written in STANDBY with
// torque off, and the caller must first lengthen the independent watchdog's timeout
// (the board wraps this in WatchdogStretchedFlash) or the 20 ms dog resets the board
// mid-erase. A reset there is safe (the store keeps a valid copy), but the save is lost.

#include <cstdint>

#include "hal/flash_sectors.hpp"
#include "platform/stm32f4/registers.hpp"

namespace twip::stm32f4 {

class InternalFlash final : public hal::FlashSectors {
 public:
  struct Params {
    uint32_t first_sector = 10;         // device sector number of the store's sector 0
    uint32_t sector_count = 2;          // store sectors, consecutive device sectors
    uint32_t sector_words = 32768;      // 128 KiB sectors
    uint32_t polls = 200'000'000;       // BSY polls before giving up (> 4 s at 168 MHz)
  };

  // `memory` is where the store's first sector is mapped (0x080C0000 on the board; a RAM
  // buffer in host tests, which stand in for the flash array with plain memory).
  InternalFlash(FlashRegs& regs, volatile uint32_t* memory, const Params& params)
      : regs_(regs), memory_(memory), p_(params) {}

  uint32_t sector_words() const override { return p_.sector_words; }
  bool erase(uint32_t sector) override;
  bool program(uint32_t sector, uint32_t index, uint32_t word) override;
  uint32_t read(uint32_t sector, uint32_t index) const override {
    return memory_[sector * p_.sector_words + index];
  }

  // Locks the flash controller again (RM0090 3.5.1); the next erase/program unlocks it.
  // Called once a save is complete (the board: after every tick's drain; one CR read when
  // already locked).
  void lock();
  uint32_t last_error() const { return last_error_; }  // the SR error bits of the last failure

 private:
  bool unlock();
  bool wait_idle();
  void clear_flags();
  bool finish();  // waits, then checks and clears the error flags

  FlashRegs& regs_;
  volatile uint32_t* memory_;
  Params p_;
  uint32_t last_error_ = 0;
};

}  // namespace twip::stm32f4
