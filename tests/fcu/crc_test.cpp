// Check values from the CRC catalogue (the CRC of the ASCII string "123456789").
#include "fcu/crc.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace loong::fcu {
namespace {

std::span<const std::uint8_t> check_string() {
  static const char* s = "123456789";
  return {reinterpret_cast<const std::uint8_t*>(s), std::strlen(s)};
}

TEST(Crc, Crc8DvbS2CatalogueCheckValue) {
  EXPECT_EQ(crc8_dvb_s2(check_string()), 0xBC);
}

TEST(Crc, Crc16Mcrf4xxCatalogueCheckValue) {
  EXPECT_EQ(crc16_mcrf4xx(check_string()), 0x6F91);
}

TEST(Crc, EmptyInputGivesInit) {
  EXPECT_EQ(crc8_dvb_s2({}), 0x00);
  EXPECT_EQ(crc16_mcrf4xx({}), 0xFFFF);
}

TEST(Crc, IncrementalEqualsWhole) {
  const auto s = check_string();
  std::uint8_t c8 = crc8_dvb_s2(s.first(4));
  c8 = crc8_dvb_s2(s.subspan(4), c8);
  EXPECT_EQ(c8, 0xBC);
  std::uint16_t c16 = crc16_mcrf4xx(s.first(3));
  c16 = crc16_mcrf4xx(s.subspan(3), c16);
  EXPECT_EQ(c16, 0x6F91);
}

// The CRC-16/MCRF4XX residue property: appending the CRC (little-endian) to a message gives a
// CRC of 0 for a reflected CRC with xorout 0 — an algebraic check independent of the table.
TEST(Crc, Crc16AppendedCrcGivesZero) {
  std::vector<std::uint8_t> m(check_string().begin(), check_string().end());
  const std::uint16_t c = crc16_mcrf4xx(m);
  m.push_back(static_cast<std::uint8_t>(c & 0xFF));
  m.push_back(static_cast<std::uint8_t>(c >> 8));
  EXPECT_EQ(crc16_mcrf4xx(m), 0x0000);
}

TEST(Crc, Crc8AppendedCrcGivesZero) {
  std::vector<std::uint8_t> m(check_string().begin(), check_string().end());
  m.push_back(crc8_dvb_s2(m));
  EXPECT_EQ(crc8_dvb_s2(m), 0x00);
}

}  // namespace
}  // namespace loong::fcu
