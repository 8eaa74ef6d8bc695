// bxCAN driver logic on a fake register block: bit timing, filters, mailboxes, FIFO0,
// bus-off recovery.
#include <doctest/doctest.h>

#include "platform/stm32f4/bxcan.hpp"
#include "platform/stm32f4/board_config.hpp"

using namespace twip;
using namespace twip::stm32f4;

namespace {

// RM0090 32.7.4: a 16-bit mask-mode filter accepts when (frame bits ^ id) & mask == 0.
bool accepts(uint32_t filter_word, uint32_t std_id, bool rtr) {
  const uint32_t frame16 = (std_id << 5) | (rtr ? 1u << 4 : 0u);
  return ((frame16 ^ (filter_word & 0xFFFFu)) & (filter_word >> 16)) == 0;
}

bool board_accepts(const CanFilterBanks& b, uint32_t id, bool rtr = false) {
  for (size_t i = 0; i < b.bank.size(); ++i) {
    if (!(b.active_mask & (1u << i))) continue;
    if (accepts(b.bank[i].fr1, id, rtr) || accepts(b.bank[i].fr2, id, rtr)) return true;
  }
  return false;
}

BxCanParams board_params() {
  BxCanParams p;
  p.filters = board::kCanFilters.data();
  p.filter_count = board::kCanFilters.size();
  p.mode_change_polls = 10;
  p.recovery.holdoff_ticks = 3;
  p.recovery.rejoin_ticks = 2;
  return p;
}

}  // namespace

TEST_CASE("GIVEN the 42 MHz APB1 clock WHEN timing 1 Mbit/s THEN the bit is 14 quanta of 3 clocks, sampled at 12/14") {
  const CanBitTiming t = compute_can_bit_timing(CanBitTimingParams{});
  REQUIRE(t.valid);
  CHECK(t.prescaler == 3);
  CHECK(t.quanta() == 14);
  CHECK(42'000'000u / (t.prescaler * t.quanta()) == 1'000'000u);  // exact rate
  CHECK(t.ts1_tq == 11);
  CHECK(t.ts2_tq == 2);
  CHECK(t.sample_point() == doctest::Approx(12.0 / 14.0));
  CHECK(t.btr() == 0x001A0002u);  // SJW 1, TS2 2, TS1 11, BRP 3 (register fields are n - 1)
}

TEST_CASE("GIVEN a clock with no exact split WHEN timing THEN the result is invalid, not approximate") {
  CanBitTimingParams p;
  p.pclk_hz = 7'000'000;  // 7 quanta per bit at most: bxCAN needs 8
  CHECK_FALSE(compute_can_bit_timing(p).valid);
  p.pclk_hz = 42'000'000;
  p.sjw_tq = 5;
  CHECK(p.validate() == doctest::String("sjw_tq"));
}

TEST_CASE("GIVEN the board's filters WHEN built THEN both motor nodes, SYNC, the drive command and parameter requests pass and nothing else") {
  const CanFilterBanks b = build_can_filter_banks(board::kCanFilters.data(), board::kCanFilters.size());
  REQUIRE(b.valid);
  CHECK(b.active_mask == 0b111u);                      // 5 filters in 3 banks
  CHECK(b.bank[2].fr1 == ((((0x7FFu << 5) | 0x18u) << 16) | (0x130u << 5)));
  CHECK(b.bank[2].fr2 == b.bank[2].fr1);               // the odd last slot repeats it
  CHECK(b.bank[0].fr1 == ((((0x7E0u << 5) | 0x18u) << 16) | (0x020u << 5)));
  CHECK(b.bank[1].fr2 == ((((0x7FFu << 5) | 0x18u) << 16) | (0x090u << 5)));
  CHECK(board_accepts(b, 0x021));                      // node 1 heartbeat
  CHECK(board_accepts(b, 0x049));                      // node 2 encoder estimates
  CHECK(board_accepts(b, 0x080));                      // SYNC
  CHECK(board_accepts(b, 0x090));                      // operator drive command
  CHECK(board_accepts(b, 0x130));                      // parameter request
  CHECK_FALSE(board_accepts(b, 0x131));                // parameter response: ours
  CHECK_FALSE(board_accepts(b, 0x091));
  CHECK_FALSE(board_accepts(b, 0x061));                // node 3
  CHECK_FALSE(board_accepts(b, 0x081));
  CHECK_FALSE(board_accepts(b, 0x100));                // IMU frames are ours, not for us
  CHECK_FALSE(board_accepts(b, 0x021, true));          // remote frames are dropped
}

TEST_CASE("GIVEN too many or too wide filters WHEN built THEN the set is refused") {
  CanFilter wide{0x800, 0x7FF};
  CHECK_FALSE(build_can_filter_banks(&wide, 1).valid);
  CHECK_FALSE(build_can_filter_banks(board::kCanFilters.data(), 0).valid);
  std::array<CanFilter, kMaxCanFilters + 1> many{};
  CHECK_FALSE(build_can_filter_banks(many.data(), many.size()).valid);
}

TEST_CASE("GIVEN a controller that never acknowledges WHEN initialised THEN init fails after the poll bound") {
  CanRegs regs{};
  BxCan can(regs);
  CHECK(can.init(board_params()) == hal::CanResult::kError);
  CHECK((regs.MCR & can::kMcrInrq) != 0);  // it asked
}

TEST_CASE("GIVEN initialisation mode WHEN configured THEN timing, filters and the FIFO0 interrupt are set") {
  CanRegs regs{};
  regs.MSR = can::kMsrInak;
  BxCan can(regs);
  REQUIRE(can.enter_init());
  REQUIRE(can.configure(board_params()));
  CHECK(regs.BTR == 0x001A0002u);
  CHECK(regs.FA1R == 0b111u);
  CHECK((regs.FMR & can::kFmrFinit) == 0);  // filters active again
  CHECK(regs.FS1R == 0);                    // 16-bit scale
  CHECK(regs.FM1R == 0);                    // mask mode
  CHECK(regs.IER == can::kIerFmpie0);
  CHECK((regs.MCR & can::kMcrTxfp) != 0);
  CHECK((regs.MCR & can::kMcrAbom) == 0);   // bus-off is ours to handle
  regs.MSR = 0;
  CHECK(can.leave_init());
  CHECK((regs.MCR & can::kMcrInrq) == 0);
}

TEST_CASE("GIVEN free mailboxes WHEN frames are sent THEN the lowest free one gets id, length and little-endian data") {
  CanRegs regs{};
  BxCan can(regs);
  hal::CanFrame f;
  f.id = 0x02E;
  f.dlc = 4;
  f.data = {0x11, 0x22, 0x33, 0x44, 0, 0, 0, 0};
  regs.TSR = can::kTsrTme0 << 1 | can::kTsrTme0 << 2;  // mailbox 0 busy
  REQUIRE(can.send(f) == hal::CanResult::kOk);
  CHECK(regs.tx[1].TIR == ((0x02Eu << 21) | can::kIrTxrq));
  CHECK(regs.tx[1].TDTR == 4u);
  CHECK(regs.tx[1].TDLR == 0x44332211u);
  CHECK(regs.tx[0].TIR == 0u);

  f.extended = true;
  f.id = 0x1ABCDEF;
  regs.TSR = can::kTsrTme0;
  REQUIRE(can.send(f) == hal::CanResult::kOk);
  CHECK(regs.tx[0].TIR == ((0x1ABCDEFu << 3) | can::kIrIde | can::kIrTxrq));
}

TEST_CASE("GIVEN all three mailboxes busy WHEN a frame is sent THEN it is refused and counted") {
  CanRegs regs{};
  BxCan can(regs);
  CHECK(can.send(hal::CanFrame{}) == hal::CanResult::kTxFull);
  hal::CanFrame bad;
  bad.dlc = 9;
  CHECK(can.send(bad) == hal::CanResult::kError);
  CHECK(can.error_status().tx_failed == 2);
}

TEST_CASE("GIVEN a frame in FIFO0 WHEN the interrupt runs THEN it is queued, released, and read once") {
  CanRegs regs{};
  BxCan can(regs);
  regs.rx[0].RIR = 0x049u << 21;
  regs.rx[0].RDTR = 0xF;  // a DLC field above 8 is clamped to 8
  regs.rx[0].RDLR = 0x04030201u;
  regs.rx[0].RDHR = 0x08070605u;
  regs.RF0R = 1;  // FMP0 = 1
  can.on_rx_interrupt();
  CHECK(regs.RF0R == can::kRfrRfom);  // released (the fake shows no more frames)
  hal::CanFrame f;
  REQUIRE(can.receive(f, 0) == hal::CanResult::kOk);
  CHECK(f.id == 0x049u);
  CHECK_FALSE(f.extended);
  CHECK(f.dlc == 8);
  CHECK(f.data[0] == 1);
  CHECK(f.data[7] == 8);
  CHECK(can.receive(f, 1000) == hal::CanResult::kTimeout);
}

TEST_CASE("GIVEN a short frame and a FIFO overrun WHEN received THEN bytes past dlc are zero and the loss is counted") {
  CanRegs regs{};
  BxCan can(regs);
  regs.rx[0].RIR = (0x12345u << 3) | can::kIrIde;
  regs.rx[0].RDTR = 2;
  regs.rx[0].RDLR = 0xFFFFFFFFu;
  regs.RF0R = can::kRfrFovr;  // a lost frame is flagged...
  can.on_rx_interrupt();
  CHECK(regs.RF0R == can::kRfrFovr);  // ...and cleared by writing 1
  regs.RF0R = 1;
  can.on_rx_interrupt();
  hal::CanFrame f;
  REQUIRE(can.receive(f, 0) == hal::CanResult::kOk);
  CHECK(f.extended);
  CHECK(f.id == 0x12345u);
  CHECK(f.data[1] == 0xFF);
  CHECK(f.data[2] == 0);
  CHECK(can.error_status().rx_dropped == 1);
}

TEST_CASE("GIVEN a bus-off WHEN polled THEN pending transmits are aborted, sends refused, and a restart follows the hold-off") {
  CanRegs regs{};
  regs.MSR = can::kMsrInak;
  BxCan can(regs);
  REQUIRE(can.enter_init());
  REQUIRE(can.configure(board_params()));
  regs.ESR = can::kEsrBoff | (255u << can::kEsrTecShift);
  can.poll_errors();
  CHECK(regs.TSR == (can::kTsrAbrq0 | can::kTsrAbrq0 << 8 | can::kTsrAbrq0 << 16));
  CHECK(can.error_status().state == hal::CanBusState::kBusOff);
  CHECK(can.error_status().tx_error_counter == 255);
  regs.TSR = can::kTsrTme0;
  CHECK(can.send(hal::CanFrame{}) == hal::CanResult::kBusOff);
  regs.MCR = 0;
  can.poll_errors();
  can.poll_errors();
  CHECK((regs.MCR & can::kMcrInrq) == 0);
  can.poll_errors();  // third tick of hold-off: restart through init mode (INAK is 1 here)
  CHECK(can.recovery_state() == CanBusOffRecovery::State::kRejoining);
  regs.ESR = 0;
  can.poll_errors();
  CHECK(can.recovery_state() == CanBusOffRecovery::State::kActive);
  CHECK(can.send(hal::CanFrame{}) == hal::CanResult::kOk);
}

TEST_CASE("GIVEN a bus that stays off WHEN recovery runs THEN it retries once per hold-off, never every tick") {
  CanBusOffRecovery r(CanBusOffRecoveryParams{10, 5});
  CHECK(r.update(true) == CanBusOffRecovery::Action::kAbortTransmits);
  int restarts = 0;
  for (int tick = 0; tick < 150; ++tick) restarts += r.update(true) == CanBusOffRecovery::Action::kRestart;
  CHECK(restarts == 10);  // 150 ticks / (10 hold-off + 5 rejoin)
  CHECK(r.bus_off_events() == 1);
  CHECK(CanBusOffRecoveryParams{0, 5}.validate() == doctest::String("holdoff_ticks"));
}

TEST_CASE("GIVEN error frames on the bus WHEN polled THEN each new last-error-code counts once") {
  CanRegs regs{};
  BxCan can(regs);
  regs.ESR = 3u << can::kEsrLecShift;  // form error
  can.poll_errors();
  CHECK(can.error_status().error_frames == 1);
  CHECK((regs.ESR & can::kEsrLecMask) == can::kEsrLecMask);  // parked at 7
  can.poll_errors();
  CHECK(can.error_status().error_frames == 1);
  regs.ESR = can::kEsrEpvf | (130u << can::kEsrRecShift);
  can.poll_errors();
  CHECK(can.error_status().state == hal::CanBusState::kErrorPassive);
  CHECK(can.error_status().rx_error_counter == 130);
}
