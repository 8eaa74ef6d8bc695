#include <doctest/doctest.h>

#include <cmath>

#include "firmware/loop/sensor_scaling.hpp"
#include "firmware/protocol/imu_frames.hpp"
#include "firmware/protocol/sync_frame.hpp"
#include "firmware/protocol/telemetry_frames.hpp"
#include "firmware/protocol/trace_frames.hpp"
#include "tests/protocol/frame_bytes.hpp"

using namespace twip;
using namespace twip::protocol;
using twip::hal::CanFrame;
using twip::test::frame;
using twip::test::hex;

TEST_CASE("SYNC carries the tick as uint32 little-endian at 0x080") {
  const CanFrame f = encode_sync(Sync{0x01020304u});
  CHECK(f == frame(0x080, {0x04, 0x03, 0x02, 0x01}));
  const auto d = decode_sync(f);
  REQUIRE(d.ok());
  CHECK(d.value.tick == 0x01020304u);
  CHECK(decode_sync(frame(0x080, {0x04, 0x03, 0x02})).error == DecodeError::kWrongLength);
  CHECK(decode_sync(frame(0x081, {0, 0, 0, 0})).error == DecodeError::kWrongId);
}

TEST_CASE("an IMU sample is two frames of raw int16 with a shared sequence number") {
  ImuRaw s;
  s.gyro = {1, -1, 0x1234};
  s.accel = {0, 5460, -5460};
  s.sequence = 0xABCD;
  CHECK(encode_imu_gyro(s) == frame(0x100, {0x01, 0x00, 0xFF, 0xFF, 0x34, 0x12, 0xCD, 0xAB}));
  CHECK(encode_imu_accel(s) == frame(0x101, {0x00, 0x00, 0x54, 0x15, 0xAC, 0xEA, 0xCD, 0xAB}));
  const auto g = decode_imu_gyro(encode_imu_gyro(s));
  const auto a = decode_imu_accel(encode_imu_accel(s));
  REQUIRE(g.ok());
  REQUIRE(a.ok());
  CHECK(g.value.raw == s.gyro);
  CHECK(a.value.raw == s.accel);
  CHECK(g.value.sequence == a.value.sequence);
  // the gyro frame is not an accel frame
  CHECK(decode_imu_accel(encode_imu_gyro(s)).error == DecodeError::kWrongId);
}

TEST_CASE("a sample over CAN is the same float as the in-process sensor scaling gives") {
  ImuRaw s;
  s.gyro = {-32768, 1000, 32767};
  s.accel = {-7, 0, 5460};
  const ImuSample si = imu_sample_from_raw(s);
  for (size_t i = 0; i < 3; ++i) {
    CHECK(si.gyro_radps[i] == gyro_from_raw(s.gyro[i]));
    CHECK(si.accel_mps2[i] == accel_from_raw(s.accel[i]));
  }
  // +5460 counts is one g
  CHECK(si.accel_mps2[2] == doctest::Approx(9.80665f).epsilon(1e-6));
  CHECK(si.fresh);
}

TEST_CASE("telemetry frames match hand-built bytes") {
  ControlOutput out;
  out.telemetry.mode = Mode::kBalance;
  out.telemetry.fault = FaultCode::kNone;
  out.telemetry.theta_b_rad = 0.1f;      // 1000 counts of 1e-4 rad
  out.telemetry.alpha_hat_rad = -0.05f;  // -500 counts
  out.telemetry.theta_b_ref_rad = 0.0f;
  out.telemetry.tau_cmd_nm = 3.0f;       // 1500 counts of 2e-3 Nm
  out.telemetry.saturated = true;
  out.actuator.torque_nm = {1.5f, -1.5f};  // +-1500 counts of 1e-3 Nm
  out.actuator.enable = true;

  CHECK(hex(encode_telemetry_state(out)) == "02 00 E8 03 0C FE 00 00");
  CHECK(encode_telemetry_state(out).id == 0x110);
  CHECK(hex(encode_telemetry_torque(out)) == "DC 05 24 FA DC 05 03 00");
  CHECK(encode_telemetry_torque(out).id == 0x111);

  const auto st = decode_telemetry_state(encode_telemetry_state(out));
  REQUIRE(st.ok());
  CHECK(st.value.mode == Mode::kBalance);
  CHECK(st.value.theta_b_rad == doctest::Approx(0.1f).epsilon(1e-6));
  const auto tq = decode_telemetry_torque(encode_telemetry_torque(out));
  REQUIRE(tq.ok());
  CHECK(tq.value.torque_nm[1] == doctest::Approx(-1.5f).epsilon(1e-6));
  CHECK(tq.value.tau_cmd_nm == doctest::Approx(3.0f).epsilon(1e-6));
  CHECK(tq.value.enable);
  CHECK(tq.value.saturated);

  hal::LoopTiming timing{1000, 12, 70000, 3};
  CHECK(encode_telemetry_timing(timing) == frame(0x112, {0xE8, 0x03, 0x0C, 0x00, 0xFF, 0xFF, 0x03, 0x00}));
  const auto tm = decode_telemetry_timing(encode_telemetry_timing(timing));
  REQUIRE(tm.ok());
  CHECK(tm.value.compute_us == 65535u);  // saturated, not wrapped
}

TEST_CASE("telemetry saturates out-of-range values and marks NaN as not available") {
  ControlOutput out;
  out.actuator.torque_nm = {100.0f, -INFINITY};
  out.telemetry.theta_b_rad = NAN;
  CHECK(hex(encode_telemetry_torque(out)).substr(0, 11) == "FF 7F 01 80");
  const CanFrame st = encode_telemetry_state(out);
  CHECK(hex(st).substr(6, 5) == "00 80");
  // THEN a decoder rejects the "not available" field like a NaN float
  CHECK(decode_telemetry_state(st).error == DecodeError::kNonFinite);
}

TEST_CASE("telemetry decoders reject undefined modes, stray flags and wrong lengths") {
  CHECK(decode_telemetry_state(frame(0x110, {4, 0, 0, 0, 0, 0, 0, 0})).error == DecodeError::kBadValue);
  CHECK(decode_telemetry_state(frame(0x110, {1, 11, 0, 0, 0, 0, 0, 0})).error == DecodeError::kBadValue);  // 10 is kRunaway, the last code
  CHECK(decode_telemetry_torque(frame(0x111, {0, 0, 0, 0, 0, 0, 0x04, 0})).error == DecodeError::kBadValue);
  CHECK(decode_telemetry_timing(frame(0x112, {0, 0, 0, 0, 0, 0, 0})).error == DecodeError::kWrongLength);
  // the trace's command frame carries the tracking hold in flag bit 2 (the torque frame does not)
  const auto hold = decode_trace_command(frame(0x115, {0, 0, 0, 0, 2, 0, 0x05, 0}));
  REQUIRE(hold.ok());
  CHECK(hold.value.tracking_hold);
  CHECK(hold.value.enable);
  CHECK_FALSE(hold.value.saturated);
  CHECK(decode_trace_command(frame(0x115, {0, 0, 0, 0, 2, 0, 0x08, 0})).error == DecodeError::kBadValue);
}

TEST_CASE("the operator status and link frames match hand-built bytes; the heading is sent modulo one turn") {
  TelemetryStatus st;
  st.heading_rad = -1.25f;        // -12500 counts of 1e-4 rad
  st.yaw_rate_radps = 0.5f;       // 500 counts of 1e-3 rad/s
  st.yaw_rate_ref_radps = -2.75f; // -2750 counts
  st.arm_ready = true;
  st.link_fresh = true;
  st.config_error = 2;            // motors
  CHECK(hex(encode_telemetry_status(st)) == "2C CF F4 01 42 F5 0E 02");
  CHECK(encode_telemetry_status(st).id == 0x120);
  const auto d = decode_telemetry_status(encode_telemetry_status(st));
  REQUIRE(d.ok());
  CHECK(d.value.heading_rad == doctest::Approx(-1.25f).epsilon(1e-6));
  CHECK(d.value.yaw_rate_ref_radps == doctest::Approx(-2.75f).epsilon(1e-6));
  CHECK_FALSE(d.value.disarming);
  CHECK(d.value.arm_ready);
  CHECK(d.value.link_fresh);
  CHECK(d.value.config_error == 2);

  st = TelemetryStatus{};
  st.heading_rad = 0.5f + 4.0f * 3.14159265f;  // two turns left, then 0.5 rad
  st.disarming = true;
  CHECK(hex(encode_telemetry_status(st)) == "88 13 00 00 00 00 01 00");

  // the config source in bits 4-5, restart needed in bit 6
  st = TelemetryStatus{};
  st.config_source = 2;  // store sector B
  st.params_unapplied = true;
  CHECK(hex(encode_telemetry_status(st)) == "00 00 00 00 00 00 60 00");
  const auto src = decode_telemetry_status(encode_telemetry_status(st));
  REQUIRE(src.ok());
  CHECK(src.value.config_source == 2);
  CHECK(src.value.params_unapplied);
  st.config_source = 1;
  st.params_unapplied = false;
  CHECK(hex(encode_telemetry_status(st)) == "00 00 00 00 00 00 10 00");

  // the runaway monitor's tracking hold in bit 7
  st = TelemetryStatus{};
  st.tracking_hold = true;
  CHECK(hex(encode_telemetry_status(st)) == "00 00 00 00 00 00 80 00");
  const auto hold = decode_telemetry_status(encode_telemetry_status(st));
  REQUIRE(hold.ok());
  CHECK(hold.value.tracking_hold);
  CHECK_FALSE(hold.value.disarming);

  CHECK(hex(encode_telemetry_link(TelemetryLink{70000, 3, 513, 7, 300})) == "FF FF 03 00 01 02 07 FF");
  CHECK(encode_telemetry_link(TelemetryLink{}).id == 0x121);
  const auto l = decode_telemetry_link(encode_telemetry_link(TelemetryLink{1, 2, 3, 4, 5}));
  REQUIRE(l.ok());
  CHECK(l.value.bad_format == 3u);
  CHECK(l.value.skipped_counter == 5u);
}

TEST_CASE("the status decoder rejects an undefined config source and a config error without its flag") {
  // (every bit of the flag byte is defined since bit 7 became the tracking hold)
  CanFrame f = encode_telemetry_status(TelemetryStatus{});
  f.data[6] = 0x30;  // config source 3: no such source
  CHECK(decode_telemetry_status(f).error == DecodeError::kBadValue);
  f.data[6] = 0x00;
  f.data[7] = 3;
  CHECK(decode_telemetry_status(f).error == DecodeError::kBadValue);
  f.dlc = 7;
  CHECK(decode_telemetry_status(f).error == DecodeError::kWrongLength);
}

TEST_CASE("a status heading has one code per angle: +pi sends the code of -pi, a code past a half turn is rejected") {
  // Found by fuzz_telemetry_frames (tests/fuzz/crashes/telemetry_frames/): a heading of
  // 32264 counts decoded to 3.2264 rad, which re-encoded as -3.0568 rad.
  TelemetryStatus st;
  st.heading_rad = 3.14159f;
  const hal::CanFrame f = encode_telemetry_status(st);
  CHECK(static_cast<int16_t>(f.data[0] | (f.data[1] << 8)) == -31416);
  const auto d = decode_telemetry_status(f);
  REQUIRE(d.ok());
  CHECK(encode_telemetry_status(d.value) == f);
  hal::CanFrame past = f;
  past.data[0] = 0x08;  // 32264 counts = 3.2264 rad
  past.data[1] = 0x7e;
  CHECK(decode_telemetry_status(past).error == DecodeError::kOutOfRange);
}
