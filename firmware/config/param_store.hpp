#pragma once
// ParamStore: a block of parameter words kept in two flash sectors, each copy with a
// sequence number and a CRC-32, written so that a power loss at any point leaves a copy to
// boot from (ArduPilot's and PX4's flash parameter stores keep two sectors the same way).
//
//   twip::config::ParamStore store{flash, twip::config::ParamStore::Params{}};
//   uint32_t words[N];
//   const StoredCopy c = store.load(words, N);   // c.source: kDefaults when no valid copy
//   store.save(words, N);                        // in STANDBY only: erasing stalls the CPU
//
// A copy is, word by word: [0] magic, [1] sequence, [2] schema << 16 | payload words,
// [3] CRC-32 over words 1..2 and the payload, [4..] the payload. save() writes the sector
// that does not hold the newest valid copy: erase, every word but the magic, read back and
// check, then the magic last. Until that last word is whole the new copy is not valid and
// the old one, in the other sector, is untouched; once it is, the new copy's higher
// sequence number makes it the one load() returns. The schema is the layout of the payload
// (the parameter table's version): a copy of another schema is never loaded.

#include <cstdint>

#include "hal/flash_sectors.hpp"

namespace twip::config {

enum class StoreSource : uint8_t {
  kDefaults = 0,  // no valid copy of this schema: the caller keeps its compiled-in defaults
  kSectorA = 1,
  kSectorB = 2,
};

struct StoredCopy {
  StoreSource source = StoreSource::kDefaults;
  uint32_t sequence = 0;  // of the copy loaded (0 with kDefaults)
  uint32_t words = 0;     // payload words copied out
};

enum class SaveResult : uint8_t {
  kOk = 0,
  kTooLarge = 1,      // the payload does not fit a sector beside the header, or exceeds 65535 words
  kEraseFailed = 2,   // the device reported an error erasing the target sector
  kProgramFailed = 3, // the device reported an error programming a word
  kVerifyFailed = 4,  // a word read back differs from what was programmed
};

const char* to_string(SaveResult r);

class ParamStore {
 public:
  static constexpr uint32_t kMagic = 0x31505754u;  // "TWP1" little-endian
  static constexpr uint32_t kHeaderWords = 4;

  struct Params {
    uint32_t sector_a = 0;  // device sector of the first copy
    uint32_t sector_b = 1;  // device sector of the second copy; must differ from sector_a
    uint16_t schema = 1;    // payload layout id; 0 is reserved (never a valid layout)

    const char* validate() const;  // nullptr, or the bad field
  };

  ParamStore(hal::FlashSectors& flash, const Params& params) : flash_(flash), p_(params) {}

  // The newest valid copy of this schema whose payload fits `capacity_words`, copied into
  // `out`; kDefaults (and `out` untouched) when there is none.
  StoredCopy load(uint32_t* out, uint32_t capacity_words) const;

  // Writes a new copy of `n` payload words. On any failure the newest valid copy before the
  // call is still the one load() returns.
  SaveResult save(const uint32_t* payload, uint32_t n);

 private:
  struct Slot {
    bool valid = false;
    uint32_t sequence = 0;
    uint32_t words = 0;
  };
  Slot inspect(uint32_t sector) const;
  // The sector holding the newest valid copy (kDefaults: none), and that copy.
  StoreSource newest(Slot& slot) const;
  uint32_t sector_of(StoreSource s) const { return s == StoreSource::kSectorB ? p_.sector_b : p_.sector_a; }

  hal::FlashSectors& flash_;
  Params p_;
};

}  // namespace twip::config
