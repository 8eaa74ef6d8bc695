#pragma once
// The controller board's wiring, laid out like the common robot controller boards (BMI088
// on SPI1 with one chip select per die, bxCAN1 to the motor drivers, USART1 console).
// Alternate functions from the STM32F407 datasheet (DS8626) table 9.

#include <array>
#include <cstdint>

#include "firmware/protocol/can_id_map.hpp"
#include "platform/stm32f4/can_filter_banks.hpp"
#include "platform/stm32f4/gpio.hpp"

namespace twip::stm32f4::board {

using gpio::Mode;

inline constexpr PinConfig kUsart1Tx{'A', 9, Mode::kAlternate, 7};
inline constexpr PinConfig kUsart1Rx{'B', 7, Mode::kAlternate, 7, gpio::Pull::kUp};
inline constexpr PinConfig kSpi1Sck{'B', 3, Mode::kAlternate, 5};
inline constexpr PinConfig kSpi1Miso{'B', 4, Mode::kAlternate, 5};
inline constexpr PinConfig kSpi1Mosi{'A', 7, Mode::kAlternate, 5};
inline constexpr PinConfig kAccelCs{'A', 4, Mode::kOutput};
inline constexpr PinConfig kGyroCs{'B', 0, Mode::kOutput};
inline constexpr PinConfig kCan1Rx{'D', 0, Mode::kAlternate, 9, gpio::Pull::kUp};
inline constexpr PinConfig kCan1Tx{'D', 1, Mode::kAlternate, 9};

inline constexpr std::array<PinConfig, 9> kPins{kUsart1Tx, kUsart1Rx, kSpi1Sck, kSpi1Miso, kSpi1Mosi,
                                                kAccelCs,  kGyroCs,   kCan1Rx,  kCan1Tx};

inline constexpr uint32_t kConsoleBaud = 115200;
inline constexpr uint32_t kSpiBrCode = 3;          // 84 MHz / 16 = 5.25 MHz
inline constexpr uint32_t kWatchdogTimeoutMs = 20;  // 20 missed ticks at 1 kHz
inline constexpr uint32_t kEraseWatchdogTimeoutMs = 6000;  // ms while a parameter save erases a sector (<= 4 s)
// The parameter store's two sectors: device sectors 10 and 11 (128 KiB each), past the image.
inline constexpr uint32_t kParamFlashAddress = 0x080C0000;
inline constexpr uint8_t kIrqPriority = 5;         // one level for all: handlers never nest

// The frames the board listens to: both motor nodes (every CANSimple command of the node),
// SYNC, the operator's drive command and parameter requests (protocol/can_id_map.hpp).
inline constexpr std::array<CanFilter, 5> kCanFilters{{
    {uint32_t{protocol::kLeftMotorNodeId} << 5, 0x7E0},
    {uint32_t{protocol::kRightMotorNodeId} << 5, 0x7E0},
    {protocol::kSyncId, 0x7FF},
    {protocol::kDriveCommandId, 0x7FF},
    {protocol::kParamRequestId, 0x7FF},
}};

}  // namespace twip::stm32f4::board
