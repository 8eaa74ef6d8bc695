#include "firmware/config/param_store.hpp"

#include "firmware/config/crc32.hpp"

namespace twip::config {

namespace {

constexpr uint32_t kMaxPayloadWords = 0xFFFFu;

uint32_t copy_crc(uint32_t sequence, uint32_t layout, const hal::FlashSectors& flash, uint32_t sector,
                  uint32_t n) {
  Crc32 crc;
  crc.add_word(sequence);
  crc.add_word(layout);
  for (uint32_t i = 0; i < n; ++i) crc.add_word(flash.read(sector, ParamStore::kHeaderWords + i));
  return crc.value();
}

// Serial-number order (RFC 1982): a sequence that wrapped past 2^32 is still newer.
bool newer(uint32_t a, uint32_t b) { return static_cast<int32_t>(a - b) > 0; }

}  // namespace

const char* to_string(SaveResult r) {
  switch (r) {
    case SaveResult::kOk: return "ok";
    case SaveResult::kTooLarge: return "too large";
    case SaveResult::kEraseFailed: return "erase failed";
    case SaveResult::kProgramFailed: return "program failed";
    case SaveResult::kVerifyFailed: return "verify failed";
  }
  return "unknown";
}

const char* ParamStore::Params::validate() const {
  if (sector_b == sector_a) return "sector_b";
  if (schema == 0) return "schema";
  return nullptr;
}

ParamStore::Slot ParamStore::inspect(uint32_t sector) const {
  Slot s;
  if (flash_.read(sector, 0) != kMagic) return s;
  const uint32_t layout = flash_.read(sector, 2);
  const uint32_t n = layout & 0xFFFFu;
  if ((layout >> 16) != p_.schema || n > flash_.sector_words() - kHeaderWords) return s;
  const uint32_t sequence = flash_.read(sector, 1);
  if (copy_crc(sequence, layout, flash_, sector, n) != flash_.read(sector, 3)) return s;
  s.valid = true;
  s.sequence = sequence;
  s.words = n;
  return s;
}

StoreSource ParamStore::newest(Slot& slot) const {
  const Slot a = inspect(p_.sector_a);
  const Slot b = inspect(p_.sector_b);
  if (b.valid && (!a.valid || newer(b.sequence, a.sequence))) {
    slot = b;
    return StoreSource::kSectorB;
  }
  if (a.valid) {
    slot = a;
    return StoreSource::kSectorA;
  }
  slot = Slot{};
  return StoreSource::kDefaults;
}

StoredCopy ParamStore::load(uint32_t* out, uint32_t capacity_words) const {
  Slot slot;
  const StoreSource source = newest(slot);
  if (source == StoreSource::kDefaults || slot.words > capacity_words) return StoredCopy{};
  const uint32_t sector = sector_of(source);
  for (uint32_t i = 0; i < slot.words; ++i) out[i] = flash_.read(sector, kHeaderWords + i);
  return StoredCopy{source, slot.sequence, slot.words};
}

SaveResult ParamStore::save(const uint32_t* payload, uint32_t n) {
  if (n > kMaxPayloadWords || n > flash_.sector_words() - kHeaderWords) return SaveResult::kTooLarge;
  Slot current;
  const StoreSource held = newest(current);
  const uint32_t target = sector_of(held == StoreSource::kSectorA ? StoreSource::kSectorB : StoreSource::kSectorA);
  const uint32_t sequence = held == StoreSource::kDefaults ? 1u : current.sequence + 1u;
  const uint32_t layout = (uint32_t{p_.schema} << 16) | n;

  Crc32 crc;
  crc.add_word(sequence);
  crc.add_word(layout);
  for (uint32_t i = 0; i < n; ++i) crc.add_word(payload[i]);

  if (!flash_.erase(target)) return SaveResult::kEraseFailed;
  const uint32_t header[kHeaderWords] = {kMagic, sequence, layout, crc.value()};
  for (uint32_t i = 1; i < kHeaderWords; ++i) {
    if (!flash_.program(target, i, header[i])) return SaveResult::kProgramFailed;
  }
  for (uint32_t i = 0; i < n; ++i) {
    if (!flash_.program(target, kHeaderWords + i, payload[i])) return SaveResult::kProgramFailed;
  }
  for (uint32_t i = 1; i < kHeaderWords; ++i) {
    if (flash_.read(target, i) != header[i]) return SaveResult::kVerifyFailed;
  }
  for (uint32_t i = 0; i < n; ++i) {
    if (flash_.read(target, kHeaderWords + i) != payload[i]) return SaveResult::kVerifyFailed;
  }
  if (!flash_.program(target, 0, kMagic)) return SaveResult::kProgramFailed;
  if (flash_.read(target, 0) != kMagic) return SaveResult::kVerifyFailed;
  return SaveResult::kOk;
}

}  // namespace twip::config
