#pragma once
// The two checksums of the FCU wire protocols, written from their catalogue definitions (not
// from either protocol's reference code), bit by bit: a few hundred bytes per control tick do
// not need a table.
//   CRC-8/DVB-S2     poly 0xD5, init 0x00, not reflected, xorout 0x00 (MSP v2)
//   CRC-16/MCRF4XX   poly 0x1021 reflected (0x8408), init 0xFFFF, xorout 0x0000 (MAVLink's
//                    "X.25" accumulation; MAVLink feeds its CRC_EXTRA byte after the frame)
#include <cstdint>
#include <span>

namespace loong::fcu {

constexpr std::uint8_t crc8_dvb_s2_update(std::uint8_t crc, std::uint8_t byte) {
  crc ^= byte;
  for (int bit = 0; bit < 8; ++bit) {
    crc = (crc & 0x80) ? static_cast<std::uint8_t>((crc << 1) ^ 0xD5)
                       : static_cast<std::uint8_t>(crc << 1);
  }
  return crc;
}

constexpr std::uint8_t crc8_dvb_s2(std::span<const std::uint8_t> bytes, std::uint8_t crc = 0) {
  for (std::uint8_t b : bytes) crc = crc8_dvb_s2_update(crc, b);
  return crc;
}

constexpr std::uint16_t kCrc16Mcrf4xxInit = 0xFFFF;

constexpr std::uint16_t crc16_mcrf4xx_update(std::uint16_t crc, std::uint8_t byte) {
  crc ^= byte;
  for (int bit = 0; bit < 8; ++bit) {
    crc = (crc & 1) ? static_cast<std::uint16_t>((crc >> 1) ^ 0x8408)
                    : static_cast<std::uint16_t>(crc >> 1);
  }
  return crc;
}

constexpr std::uint16_t crc16_mcrf4xx(std::span<const std::uint8_t> bytes,
                                      std::uint16_t crc = kCrc16Mcrf4xxInit) {
  for (std::uint8_t b : bytes) crc = crc16_mcrf4xx_update(crc, b);
  return crc;
}

}  // namespace loong::fcu
