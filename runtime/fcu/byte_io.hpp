#pragma once
// Little-endian field writer/reader over a caller's fixed buffer: both FCU protocols put
// integers and IEEE-754 floats on the wire little-endian. Neither ever allocates or throws; an
// overrun sets a sticky flag instead (checked once per message), so a short or hostile payload
// can never read or write past its buffer.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>

namespace loong::fcu {

class ByteWriter {
 public:
  explicit ByteWriter(std::span<std::uint8_t> out) : out_(out) {}

  void u8(std::uint8_t v) { put(v, 1); }
  void u16(std::uint16_t v) { put(v, 2); }
  void u32(std::uint32_t v) { put(v, 4); }
  void i16(std::int16_t v) { put(static_cast<std::uint16_t>(v), 2); }
  void i32(std::int32_t v) { put(static_cast<std::uint32_t>(v), 4); }
  void f32(float v) { put(std::bit_cast<std::uint32_t>(v), 4); }

  std::size_t size() const { return pos_; }
  bool overflow() const { return overflow_; }

 private:
  void put(std::uint32_t v, std::size_t n) {
    if (out_.size() - pos_ < n) {
      overflow_ = true;
      return;
    }
    for (std::size_t i = 0; i < n; ++i) out_[pos_++] = static_cast<std::uint8_t>(v >> (8 * i));
  }

  std::span<std::uint8_t> out_;
  std::size_t pos_ = 0;
  bool overflow_ = false;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> in) : in_(in) {}

  std::uint8_t u8() { return static_cast<std::uint8_t>(get(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(get(2)); }
  std::uint32_t u32() { return get(4); }
  std::int16_t i16() { return static_cast<std::int16_t>(get(2)); }
  std::int32_t i32() { return static_cast<std::int32_t>(get(4)); }
  float f32() { return std::bit_cast<float>(get(4)); }

  std::size_t remaining() const { return in_.size() - pos_; }
  bool underflow() const { return underflow_; }

 private:
  std::uint32_t get(std::size_t n) {
    if (in_.size() - pos_ < n) {
      underflow_ = true;
      pos_ = in_.size();
      return 0;
    }
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v |= static_cast<std::uint32_t>(in_[pos_++]) << (8 * i);
    return v;
  }

  std::span<const std::uint8_t> in_;
  std::size_t pos_ = 0;
  bool underflow_ = false;
};

}  // namespace loong::fcu
