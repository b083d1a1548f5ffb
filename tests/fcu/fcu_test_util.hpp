#pragma once
// Small helpers shared by the FCU tests.
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

namespace loong::fcu::test {

using Bytes = std::vector<std::uint8_t>;

inline Bytes bytes(std::initializer_list<int> list) {
  Bytes b;
  for (int v : list) b.push_back(static_cast<std::uint8_t>(v));
  return b;
}

inline std::string hex(std::span<const std::uint8_t> b) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (std::uint8_t v : b) {
    s += digits[v >> 4];
    s += digits[v & 15];
    s += ' ';
  }
  return s;
}

}  // namespace loong::fcu::test
