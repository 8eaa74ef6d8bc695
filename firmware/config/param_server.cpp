#include "firmware/config/param_server.hpp"

#include <bit>
#include <string_view>

#include "firmware/config/param_table.hpp"

namespace twip::config {

namespace {

using protocol::ParamOp;
using protocol::ParamReason;
using protocol::ParamRequest;
using protocol::ParamResponse;

ParamReason reason_of(SetResult r) {
  switch (r) {
    case SetResult::kOk: return ParamReason::kOk;
    case SetResult::kNotFinite: return ParamReason::kNotFinite;
    case SetResult::kOutOfRange: return ParamReason::kOutOfRange;
    case SetResult::kNotInteger: return ParamReason::kNotInteger;
    case SetResult::kNotASign: return ParamReason::kNotASign;
  }
  return ParamReason::kOutOfRange;
}

const ParamField* field_at(uint16_t index) {
  const auto fields = param_fields();
  return index < fields.size() ? &fields[index] : nullptr;
}

}  // namespace

ParamServer::ParamServer(hal::FlashSectors& flash, const FirmwareConfig& defaults, uint32_t sector_a,
                         uint32_t sector_b)
    : store_(flash, ParamStore::Params{sector_a, sector_b, table_schema()}),
      defaults_(defaults),
      booted_(defaults),
      running_(defaults),
      staged_set_(defaults) {}

uint32_t ParamServer::to_words(const FirmwareConfig& c, uint32_t* words, uint32_t capacity) {
  uint32_t n = 0;
  for (const ParamField& f : param_fields()) {
    if (n == capacity) return 0;
    words[n++] = std::bit_cast<uint32_t>(f.get(c));
  }
  return n;
}

bool ParamServer::from_words(const uint32_t* words, uint32_t n, const FirmwareConfig& base, FirmwareConfig& out) {
  out = base;
  const auto fields = param_fields();
  if (n != fields.size()) return false;
  for (uint32_t i = 0; i < n; ++i) {
    if (set_field(out, fields[i], std::bit_cast<float>(words[i])) != SetResult::kOk) {
      out = base;
      return false;
    }
  }
  return true;
}

bool ParamServer::same(const FirmwareConfig& a, const FirmwareConfig& b) {
  for (const ParamField& f : param_fields())
    if (std::bit_cast<uint32_t>(f.get(a)) != std::bit_cast<uint32_t>(f.get(b))) return false;
  return true;
}

StoreSource ParamServer::boot() {
  uint32_t words[kMaxFields];
  const StoredCopy copy = store_.load(words, kMaxFields);
  source_ = StoreSource::kDefaults;
  stored_rejected_ = false;
  booted_ = defaults_;
  if (copy.source != StoreSource::kDefaults) {
    FirmwareConfig stored;
    if (from_words(words, copy.words, defaults_, stored) && validate(stored) == nullptr) {
      booted_ = stored;
      source_ = copy.source;
    } else {
      stored_rejected_ = true;
    }
  }
  running_ = booted_;
  staged_ = false;
  applied_revision_ = revision_;  // the app is built from booted()
  return source_;
}

// Not inlined: its payload buffer stays off the stack of commit's validate() (the board's
// worst-case stack path runs through answer()).
[[gnu::noinline]] bool ParamServer::save_running() {
  uint32_t words[kMaxFields];
  const uint32_t n = to_words(running_, words, kMaxFields);
  return n != 0 && store_.save(words, n) == SaveResult::kOk;
}

ParamResponse ParamServer::refuse(ParamResponse r, ParamReason why) const {
  r.reason = why;
  const ParamField* f = field_at(r.index);
  r.value = f != nullptr ? f->get(running_) : 0.0f;
  return r;
}

ParamResponse ParamServer::answer(const ParamRequest& q, bool standby) {
  ++counters_.answered;
  ParamResponse r;
  r.op = q.op;
  r.seq = q.seq;
  r.index = q.index;
  const bool changes = q.op == ParamOp::kSet || q.op == ParamOp::kCommit || q.op == ParamOp::kSave ||
                       q.op == ParamOp::kReset;
  const ParamField* f = field_at(q.index);
  ParamReason why = ParamReason::kOk;
  if (changes && !standby) {
    why = ParamReason::kNotInStandby;
  } else if ((q.op == ParamOp::kGet || q.op == ParamOp::kSet) && f == nullptr) {
    why = ParamReason::kUnknownIndex;
  }
  if (why != ParamReason::kOk) {
    if (q.op == ParamOp::kSet) staged_ = false;
    ++counters_.refused;
    return refuse(r, why);
  }
  switch (q.op) {
    case ParamOp::kInfo:
      staged_ = false;  // a new session: what an earlier host staged and never committed is gone
      r.index = static_cast<uint16_t>(param_fields().size());
      r.value = static_cast<float>(table_schema());
      return r;
    case ParamOp::kGet:
      r.value = f->get(running_);
      return r;
    case ParamOp::kSet: {
      if (!staged_) staged_set_ = running_;
      why = reason_of(set_field(staged_set_, *f, q.value));
      if (why != ParamReason::kOk) {
        staged_ = false;  // a batch with a bad field is never committed in part
        break;
      }
      staged_ = true;
      r.value = f->get(staged_set_);
      return r;
    }
    case ParamOp::kCommit: {
      if (!staged_) return r;
      staged_ = false;
      if (const char* bad = validate(staged_set_)) {
        const int i = field_index(bad);
        r.index = i < 0 ? protocol::kNoField : static_cast<uint16_t>(i);
        why = ParamReason::kConfigInvalid;
        break;
      }
      running_ = staged_set_;
      ++revision_;
      return r;
    }
    case ParamOp::kSave:
      if (!save_running()) {
        why = ParamReason::kStoreFailed;
        break;
      }
      return r;
    case ParamOp::kReset:
      running_ = defaults_;
      staged_ = false;
      ++revision_;
      return r;
  }
  if (why == ParamReason::kOk) why = ParamReason::kBadOp;
  ++counters_.refused;
  return refuse(r, why);
}

bool ParamServer::handle(const hal::CanFrame& frame, bool standby, hal::CanFrame& response) {
  const auto d = protocol::decode_param_request(frame);
  if (d.ok()) {
    response = protocol::encode_param_response(answer(d.value, standby));
    return true;
  }
  if (d.error != protocol::DecodeError::kBadValue && d.error != protocol::DecodeError::kNonFinite) {
    ++counters_.malformed;
    return false;
  }
  ParamResponse r;
  r.op = d.value.op;
  r.seq = d.value.seq;
  r.index = d.value.index;
  ++counters_.answered;
  ++counters_.refused;
  response = protocol::encode_param_response(
      refuse(r, d.error == protocol::DecodeError::kNonFinite ? ParamReason::kNotFinite : ParamReason::kBadOp));
  return true;
}

}  // namespace twip::config
