// IMU frames and the firmware app's CanImu receiver, fed a sequence of frames with a read()
// after any frame whose tick byte has bit 7 set. Properties: an accepted gyro/accel frame
// re-encodes to the very frame; a frame CanImu rejects (not an IMU id, or malformed)
// leaves its state as it was, only counted; what read() hands the loop is finite.
#include <cmath>

#include "firmware/app/can_imu.hpp"
#include "firmware/protocol/can_id_map.hpp"
#include "fuzz_input.hpp"

using namespace twip;

namespace {

bool same_sample(const ImuSample& a, const ImuSample& b) {
  return a.gyro_radps == b.gyro_radps && a.accel_mps2 == b.accel_mps2 && a.fresh == b.fresh;
}

// Observable state, read on copies: the next read(), and what one more half completes.
bool same_state(const app::CanImu& a, const app::CanImu& b) {
  app::CanImu ca = a, cb = b;
  if (!same_sample(ca.read(), cb.read())) return false;
  if (ca.unpaired_frames() != cb.unpaired_frames()) return false;
  for (const bool gyro : {true, false}) {
    app::CanImu pa = a, pb = b;
    for (uint16_t seq : {uint16_t{0}, uint16_t{1}}) {
      protocol::ImuRaw raw;
      raw.sequence = seq;
      const hal::CanFrame half = gyro ? protocol::encode_imu_gyro(raw) : protocol::encode_imu_accel(raw);
      pa.accept(half);
      pb.accept(half);
      if (!same_sample(pa.read(), pb.read()) || pa.unpaired_frames() != pb.unpaired_frames()) return false;
    }
  }
  return true;
}

void check_round_trip(const hal::CanFrame& f) {
  protocol::ImuRaw raw;
  if (const auto g = protocol::decode_imu_gyro(f); g.ok()) {
    raw.gyro = g.value.raw;
    raw.sequence = g.value.sequence;
    TWIP_FUZZ_CHECK(protocol::encode_imu_gyro(raw) == f);
  }
  if (const auto a = protocol::decode_imu_accel(f); a.ok()) {
    raw.accel = a.value.raw;
    raw.sequence = a.value.sequence;
    TWIP_FUZZ_CHECK(protocol::encode_imu_accel(raw) == f);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::FuzzInput in(data, size);
  app::CanImu imu;
  while (!in.empty()) {
    const bool read_after = (in.u8() & 0x80u) != 0;
    const hal::CanFrame f = in.frame();
    check_round_trip(f);
    const app::CanImu before = imu;
    const uint32_t malformed = imu.malformed_frames();
    const bool imu_frame = imu.accept(f);
    const bool decoded = protocol::decode_imu_gyro(f).ok() || protocol::decode_imu_accel(f).ok();
    TWIP_FUZZ_CHECK(imu_frame == (!f.extended && (f.id == protocol::kImuGyroId || f.id == protocol::kImuAccelId)));
    if (!decoded) {
      TWIP_FUZZ_CHECK(same_state(before, imu));
      TWIP_FUZZ_CHECK(imu.malformed_frames() == malformed + (imu_frame ? 1u : 0u));
    }
    if (read_after) {
      const ImuSample s = imu.read();
      for (int i = 0; i < 3; ++i) TWIP_FUZZ_CHECK(std::isfinite(s.gyro_radps[i]) && std::isfinite(s.accel_mps2[i]));
    }
  }
  return 0;
}
