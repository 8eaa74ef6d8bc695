#include "platform/stm32f4/internal_flash.hpp"

namespace twip::stm32f4 {

bool InternalFlash::wait_idle() {
  for (uint32_t i = 0; i < p_.polls; ++i) {
    if ((regs_.SR & flash::kSrBsy) == 0) return true;
  }
  return false;
}

bool InternalFlash::unlock() {
  if (!wait_idle()) return false;
  if ((regs_.CR & flash::kCrLock) != 0) {
    regs_.KEYR = flash::kKey1;
    regs_.KEYR = flash::kKey2;
  }
  clear_flags();  // what an earlier operation left
  return (regs_.CR & flash::kCrLock) == 0;
}

void InternalFlash::clear_flags() {
  const uint32_t set = regs_.SR & (flash::kSrErrors | flash::kSrEop);
  if (set != 0) regs_.SR = set;  // rc_w1: writing a flag's bit clears it, a 0 leaves the others
}

bool InternalFlash::finish() {
  const bool idle = wait_idle();
  last_error_ = regs_.SR & flash::kSrErrors;
  clear_flags();
  return idle && last_error_ == 0;
}

void InternalFlash::lock() {
  const uint32_t cr = regs_.CR;
  if ((cr & flash::kCrLock) == 0) regs_.CR = cr | flash::kCrLock;
}

bool InternalFlash::erase(uint32_t sector) {
  if (sector >= p_.sector_count || !unlock()) return false;
  const uint32_t snb = p_.first_sector + sector;
  regs_.CR = flash::kCrPsizeX32 | flash::kCrSer | (snb << flash::kCrSnbShift);
  regs_.CR = regs_.CR | flash::kCrStrt;
  return finish();
}

bool InternalFlash::program(uint32_t sector, uint32_t index, uint32_t word) {
  if (sector >= p_.sector_count || index >= p_.sector_words || !unlock()) return false;
  regs_.CR = flash::kCrPsizeX32 | flash::kCrPg;
  memory_[sector * p_.sector_words + index] = word;
  return finish();
}

}  // namespace twip::stm32f4
