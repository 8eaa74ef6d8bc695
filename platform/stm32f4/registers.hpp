#pragma once
// Register blocks of the STM32F407 peripherals this port uses, written from RM0090 (rev 19)
// and the Cortex-M4 generic user guide. The only place that knows addresses and bit
// positions. Drivers take a block by reference, so host tests hand them a struct in RAM.

#include <cstddef>
#include <cstdint>

namespace twip::stm32f4 {

using Reg = volatile uint32_t;

struct RccRegs {  // RM0090 7.3
  Reg CR, PLLCFGR, CFGR, CIR, AHB1RSTR, AHB2RSTR, AHB3RSTR, reserved0, APB1RSTR, APB2RSTR;
  Reg reserved1[2];
  Reg AHB1ENR, AHB2ENR, AHB3ENR, reserved2, APB1ENR, APB2ENR;
  Reg reserved3[2];
  Reg AHB1LPENR, AHB2LPENR, AHB3LPENR, reserved4, APB1LPENR, APB2LPENR;
  Reg reserved5[2];
  Reg BDCR, CSR;
};
static_assert(offsetof(RccRegs, APB1ENR) == 0x40 && offsetof(RccRegs, CSR) == 0x74);

namespace rcc {
inline constexpr uint32_t kCrHseOn = 1u << 16, kCrHseRdy = 1u << 17;
inline constexpr uint32_t kCrPllOn = 1u << 24, kCrPllRdy = 1u << 25;
inline constexpr uint32_t kPllCfgrSrcHse = 1u << 22;  // PLLM[5:0] PLLN[14:6] PLLP[17:16] PLLQ[27:24]
inline constexpr uint32_t kCfgrSwPll = 2u, kCfgrSwsMask = 3u << 2, kCfgrSwsPll = 2u << 2;
inline constexpr uint32_t kCfgrPpre1Div4 = 5u << 10, kCfgrPpre2Div2 = 4u << 13;
inline constexpr uint32_t kCsrLsiOn = 1u << 0, kCsrLsiRdy = 1u << 1;
inline constexpr uint32_t kAhb1GpioA = 1u << 0, kAhb1GpioB = 1u << 1, kAhb1GpioD = 1u << 3;
inline constexpr uint32_t kApb1Tim2 = 1u << 0, kApb1Can1 = 1u << 25, kApb1Pwr = 1u << 28;
inline constexpr uint32_t kApb2Usart1 = 1u << 4, kApb2Spi1 = 1u << 12;
}  // namespace rcc

struct FlashRegs {  // RM0090 3.9
  Reg ACR, KEYR, OPTKEYR, SR, CR, OPTCR;
};
namespace flash {
inline constexpr uint32_t kAcrLatency5Ws = 5u, kAcrPrften = 1u << 8, kAcrIcen = 1u << 9,
                          kAcrDcen = 1u << 10;
inline constexpr uint32_t kKey1 = 0x45670123u, kKey2 = 0xCDEF89ABu;  // RM0090 3.5.1 unlock
inline constexpr uint32_t kSrEop = 1u << 0, kSrOperr = 1u << 1, kSrWrperr = 1u << 4,
                          kSrPgaerr = 1u << 5, kSrPgperr = 1u << 6, kSrPgserr = 1u << 7,
                          kSrBsy = 1u << 16;
inline constexpr uint32_t kSrErrors = kSrOperr | kSrWrperr | kSrPgaerr | kSrPgperr | kSrPgserr;
inline constexpr uint32_t kCrPg = 1u << 0, kCrSer = 1u << 1, kCrSnbShift = 3,
                          kCrPsizeX32 = 2u << 8, kCrStrt = 1u << 16, kCrLock = 1u << 31;
}  // namespace flash

struct PwrRegs {  // RM0090 5.4
  Reg CR, CSR;
};
namespace pwr {
inline constexpr uint32_t kCrVosScale1 = 1u << 14;  // needed for 168 MHz
}

struct GpioRegs {  // RM0090 8.4
  Reg MODER, OTYPER, OSPEEDR, PUPDR, IDR, ODR, BSRR, LCKR, AFR[2];
};

struct SpiRegs {  // RM0090 28.5
  Reg CR1, CR2, SR, DR, CRCPR, RXCRCR, TXCRCR, I2SCFGR, I2SPR;
};
namespace spi {
inline constexpr uint32_t kCr1Cpha = 1u << 0, kCr1Cpol = 1u << 1, kCr1Mstr = 1u << 2,
                          kCr1BrShift = 3, kCr1Spe = 1u << 6, kCr1Ssi = 1u << 8,
                          kCr1Ssm = 1u << 9;
inline constexpr uint32_t kSrRxne = 1u << 0, kSrTxe = 1u << 1, kSrBsy = 1u << 7;
}  // namespace spi

namespace gpio {
enum class Mode : uint8_t { kInput = 0, kOutput = 1, kAlternate = 2, kAnalog = 3 };
enum class Pull : uint8_t { kNone = 0, kUp = 1, kDown = 2 };
inline constexpr uint8_t kSpeedVeryHigh = 3;
}  // namespace gpio

struct UsartRegs {  // RM0090 30.6
  Reg SR, DR, BRR, CR1, CR2, CR3, GTPR;
};
namespace usart {
inline constexpr uint32_t kSrOre = 1u << 3, kSrRxne = 1u << 5, kSrTxe = 1u << 7;
inline constexpr uint32_t kCr1Re = 1u << 2, kCr1Te = 1u << 3, kCr1Txeie = 1u << 7,
                          kCr1Ue = 1u << 13;
}  // namespace usart

struct TimRegs {  // RM0090 18.4 (TIM2..TIM5)
  Reg CR1, CR2, SMCR, DIER, SR, EGR, CCMR1, CCMR2, CCER, CNT, PSC, ARR, RCR, CCR[4], BDTR,
      DCR, DMAR, OR;
};
static_assert(offsetof(TimRegs, PSC) == 0x28 && offsetof(TimRegs, OR) == 0x50);
namespace tim {
inline constexpr uint32_t kCr1Cen = 1u << 0, kCr1Urs = 1u << 2, kDierUie = 1u << 0,
                          kSrUif = 1u << 0, kEgrUg = 1u << 0;
}

struct IwdgRegs {  // RM0090 19.4
  Reg KR, PR, RLR, SR;
};
namespace iwdg {
inline constexpr uint32_t kKeyUnlock = 0x5555, kKeyReload = 0xAAAA, kKeyStart = 0xCCCC;
inline constexpr uint32_t kSrBusy = 3u;  // PVU | RVU: a prescaler/reload update is in flight
}

struct CanTxMailbox {
  Reg TIR, TDTR, TDLR, TDHR;
};
struct CanRxFifoMailbox {
  Reg RIR, RDTR, RDLR, RDHR;
};
struct CanFilterBank {
  Reg FR1, FR2;
};
struct CanRegs {  // RM0090 32.9
  Reg MCR, MSR, TSR, RF0R, RF1R, IER, ESR, BTR;
  Reg reserved0[88];
  CanTxMailbox tx[3];
  CanRxFifoMailbox rx[2];
  Reg reserved1[12];
  Reg FMR, FM1R, reserved2, FS1R, reserved3, FFA1R, reserved4, FA1R;
  Reg reserved5[8];
  CanFilterBank filter[28];
};
static_assert(offsetof(CanRegs, tx) == 0x180 && offsetof(CanRegs, rx) == 0x1B0);
static_assert(offsetof(CanRegs, FMR) == 0x200 && offsetof(CanRegs, FA1R) == 0x21C);
static_assert(offsetof(CanRegs, filter) == 0x240 && sizeof(CanRegs) == 0x320);

namespace can {
inline constexpr uint32_t kMcrInrq = 1u << 0, kMcrSleep = 1u << 1, kMcrTxfp = 1u << 2,
                          kMcrAbom = 1u << 6, kMcrReset = 1u << 15;
inline constexpr uint32_t kMsrInak = 1u << 0, kMsrSlak = 1u << 1;
inline constexpr uint32_t kTsrAbrq0 = 1u << 7, kTsrAbrqStride = 8, kTsrTme0 = 1u << 26;
inline constexpr uint32_t kRfrFmpMask = 3u, kRfrFull = 1u << 3, kRfrFovr = 1u << 4,
                          kRfrRfom = 1u << 5;
inline constexpr uint32_t kIerFmpie0 = 1u << 1;
inline constexpr uint32_t kEsrEwgf = 1u << 0, kEsrEpvf = 1u << 1, kEsrBoff = 1u << 2, kEsrLecShift = 4,
                          kEsrLecMask = 7u << 4,
                          kEsrTecShift = 16, kEsrRecShift = 24;
inline constexpr uint32_t kIrTxrq = 1u << 0, kIrRtr = 1u << 1, kIrIde = 1u << 2,
                          kIrStidShift = 21, kIrExidShift = 3;
inline constexpr uint32_t kFmrFinit = 1u << 0, kFmrCan2sbShift = 8, kFmrCan2sbMask = 0x3Fu << 8;
inline constexpr int kFilterBanksCan1 = 14;  // CAN2SB reset value: banks 0..13 belong to CAN1
}  // namespace can

// Cortex-M4 system control space.
struct ScbRegs {  // 0xE000ED00
  Reg CPUID, ICSR, VTOR, AIRCR, SCR, CCR;
  volatile uint8_t SHPR[12];
  Reg SHCSR, CFSR, HFSR, DFSR, MMFAR, BFAR, AFSR;
  Reg reserved0[18];
  Reg CPACR;
};
static_assert(offsetof(ScbRegs, CPACR) == 0x88);
namespace scb {
inline constexpr uint32_t kCpacrCp10Cp11Full = 0xFu << 20;
}

struct SysTickRegs {  // 0xE000E010
  Reg CTRL, LOAD, VAL, CALIB;
};
namespace systick {
inline constexpr uint32_t kCtrlEnable = 1u << 0, kCtrlCoreClock = 1u << 2;
}

struct DwtRegs {  // 0xE0001000, data watchpoint and trace unit: the cycle counter
  Reg CTRL, CYCCNT;
};
inline constexpr uint32_t kDwtCtrlCyccntena = 1u << 0;
inline constexpr uint32_t kDemcrTrcena = 1u << 24;  // DEMCR (0xE000EDFC): enables DWT

struct NvicRegs {  // 0xE000E100
  Reg ISER[8];
  Reg reserved0[24];
  Reg ICER[8];
  Reg reserved1[24];
  Reg ISPR[8];
  Reg reserved2[24];
  Reg ICPR[8];
  Reg reserved3[88];  // IABR (8 words) and the gap up to IP
  volatile uint8_t IP[240];
};
static_assert(offsetof(NvicRegs, ICER) == 0x80 && offsetof(NvicRegs, IP) == 0x300);

// Interrupt numbers (RM0090 table 61) of the interrupts this port enables.
enum class Irq : uint8_t { kCan1Rx0 = 20, kCan1Sce = 22, kTim2 = 28, kUsart1 = 37 };
inline constexpr int kIrqCount = 82;  // STM32F407: IRQ 0..81 (81 = FPU)

// Base addresses (RM0090 table 1). Only board code calls these; tests never do.
template <typename T>
inline T& block_at(uintptr_t address) {
  return *reinterpret_cast<T*>(address);
}
inline RccRegs& rcc_regs() { return block_at<RccRegs>(0x40023800); }
inline FlashRegs& flash_regs() { return block_at<FlashRegs>(0x40023C00); }
inline PwrRegs& pwr_regs() { return block_at<PwrRegs>(0x40007000); }
inline GpioRegs& gpio_regs(char port) {
  return block_at<GpioRegs>(0x40020000u + 0x400u * static_cast<uint32_t>(port - 'A'));
}
inline SpiRegs& spi1_regs() { return block_at<SpiRegs>(0x40013000); }
inline UsartRegs& usart1_regs() { return block_at<UsartRegs>(0x40011000); }
inline TimRegs& tim2_regs() { return block_at<TimRegs>(0x40000000); }
inline IwdgRegs& iwdg_regs() { return block_at<IwdgRegs>(0x40003000); }
inline CanRegs& can1_regs() { return block_at<CanRegs>(0x40006400); }
inline ScbRegs& scb_regs() { return block_at<ScbRegs>(0xE000ED00); }
inline SysTickRegs& systick_regs() { return block_at<SysTickRegs>(0xE000E010); }
inline NvicRegs& nvic_regs() { return block_at<NvicRegs>(0xE000E100); }
inline DwtRegs& dwt_regs() { return block_at<DwtRegs>(0xE0001000); }
inline Reg& demcr_reg() { return block_at<Reg>(0xE000EDFC); }

}  // namespace twip::stm32f4
