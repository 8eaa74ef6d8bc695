#pragma once
// ParamServer: the firmware's end of the parameter protocol (firmware/protocol/param_frames.hpp)
// over the parameter table and the two-copy flash store. It holds three sets:
//   booted  - what boot() chose (the newest valid stored copy, else the compiled-in defaults):
//             the set the firmware's components are first built from
//   running - the set get and save see; changed by commit and reset only, each a new revision
//             that the firmware app applies (applied()) after its next STANDBY tick
//   staged  - fields set since the last commit, on top of running
// A set checks one field (its range and kind) and stages it; commit checks the staged set as
// a whole (config::validate()) and only then makes it the running set. A refused set or
// commit drops every staged field and leaves running untouched (a batch is never committed
// in part); info, which a host sends first, drops fields an earlier host left staged. Set,
// commit, save and reset are answered only in STANDBY (torque off: a save's erase stalls the
// CPU). A running set the app has not applied yet is unapplied() (the status frame's flag).
//
//   static twip::config::ParamServer params{flash, twip::config::FirmwareConfig{}};
//   params.boot();                                         // before building the app from booted()
//   if (params.handle(frame, in_standby, answer)) bus.send(answer);
//
// Static allocation only: the store's payload (one word per field, the float's bits, table
// order) is a fixed buffer of kMaxFields words.

#include <cstdint>

#include "firmware/config/firmware_config.hpp"
#include "firmware/config/param_store.hpp"
#include "firmware/protocol/param_frames.hpp"
#include "hal/can_frame.hpp"
#include "hal/flash_sectors.hpp"

namespace twip::config {

struct ParamServerCounters {
  uint32_t answered = 0;   // requests answered, done or refused
  uint32_t refused = 0;    // answers with a reason other than ok
  uint32_t malformed = 0;  // frames at the request id too broken to answer (length, remote, format)
};

class ParamServer {
 public:
  static constexpr uint32_t kMaxFields = 64;  // payload words: the table's rows must fit

  // `defaults`: the compiled-in set (reset's target, the boot set without a stored copy).
  // The store's two sectors on `flash`; its schema is table_schema().
  ParamServer(hal::FlashSectors& flash, const FirmwareConfig& defaults, uint32_t sector_a = 0, uint32_t sector_b = 1);

  // Chooses the boot set: the newest stored copy of this table that passes validate(), else
  // the defaults (a copy that fails is counted in stored_rejected()). Returns its source.
  StoreSource boot();

  // One request's answer; `standby`: the loop is in STANDBY with the torque off.
  protocol::ParamResponse answer(const protocol::ParamRequest& request, bool standby);
  // A frame at the request id: true with `response` to send, false when it cannot be
  // answered (counted malformed).
  bool handle(const hal::CanFrame& request, bool standby, hal::CanFrame& response);

  const FirmwareConfig& booted() const { return booted_; }
  const FirmwareConfig& running() const { return running_; }
  StoreSource source() const { return source_; }           // where booted() came from
  bool stored_rejected() const { return stored_rejected_; }  // boot found a copy that fails validate()
  // The running set's revision: +1 by every commit and reset answered ok.
  uint32_t revision() const { return revision_; }
  // The firmware app runs the running set of `revision` now.
  void applied(uint32_t revision) { applied_revision_ = revision; }
  bool unapplied() const { return applied_revision_ != revision_; }
  bool staged() const { return staged_; }
  const ParamServerCounters& counters() const { return counters_; }

  // A set as the store's payload (one float's bits per field, table order): the words written.
  static uint32_t to_words(const FirmwareConfig& c, uint32_t* words, uint32_t capacity);
  // The set from a payload of `n` words on top of `base`; false (and `out` = base) when a
  // word count or a value does not fit the table.
  static bool from_words(const uint32_t* words, uint32_t n, const FirmwareConfig& base, FirmwareConfig& out);
  // Every table field bit-identical.
  static bool same(const FirmwareConfig& a, const FirmwareConfig& b);

 private:
  protocol::ParamResponse refuse(protocol::ParamResponse r, protocol::ParamReason why) const;
  bool save_running();  // the running set to the store; false when it could not write a copy

  ParamStore store_;
  FirmwareConfig defaults_;
  FirmwareConfig booted_;
  FirmwareConfig running_;
  FirmwareConfig staged_set_;
  bool staged_ = false;
  StoreSource source_ = StoreSource::kDefaults;
  uint32_t revision_ = 0;
  uint32_t applied_revision_ = 0;
  bool stored_rejected_ = false;
  ParamServerCounters counters_{};
};

}  // namespace twip::config
