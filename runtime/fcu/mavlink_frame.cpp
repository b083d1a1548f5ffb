#include "fcu/mavlink_frame.hpp"

#include <algorithm>
#include <cstring>

#include "fcu/crc.hpp"

namespace loong::fcu {
namespace {

// CRC_EXTRA and lengths from the published common.xml/minimal.xml definitions
// (tests/fcu/mavlink_definitions_test.cpp recomputes every CRC_EXTRA from the field lists).
constexpr MavlinkMessageInfo kMessages[] = {
    {0, 50, 9, 9, "HEARTBEAT"},
    {30, 39, 28, 28, "ATTITUDE"},
    {76, 152, 33, 33, "COMMAND_LONG"},
    {77, 143, 3, 10, "COMMAND_ACK"},
    {82, 49, 39, 51, "SET_ATTITUDE_TARGET"},
};

std::uint16_t frame_crc(std::span<const std::uint8_t> covered, std::uint8_t crc_extra) {
  std::uint16_t crc = crc16_mcrf4xx(covered);
  return crc16_mcrf4xx_update(crc, crc_extra);
}

}  // namespace

const MavlinkMessageInfo* mavlink_message_info(std::uint32_t id) {
  for (const auto& m : kMessages) {
    if (m.id == id) return &m;
  }
  return nullptr;
}

std::size_t encode_mavlink_frame(const MavlinkHeader& header, std::span<const std::uint8_t> payload,
                                 std::span<std::uint8_t> out) {
  const MavlinkMessageInfo* info = mavlink_message_info(header.msgid);
  if (!info || payload.size() > kMavlinkMaxPayload || header.msgid > 0xFFFFFF ||
      header.incompat_flags != 0) {
    return 0;
  }
  std::size_t n = payload.size();
  while (n > 1 && payload[n - 1] == 0) --n;  // MAVLink 2 truncation; the first byte stays
  const std::size_t total = kMavlinkHeaderSize + n + kMavlinkChecksumSize;
  if (out.size() < total) return 0;
  out[0] = kMavlinkStx;
  out[1] = static_cast<std::uint8_t>(n);
  out[2] = header.incompat_flags;
  out[3] = header.compat_flags;
  out[4] = header.seq;
  out[5] = header.sysid;
  out[6] = header.compid;
  out[7] = static_cast<std::uint8_t>(header.msgid & 0xFF);
  out[8] = static_cast<std::uint8_t>((header.msgid >> 8) & 0xFF);
  out[9] = static_cast<std::uint8_t>((header.msgid >> 16) & 0xFF);
  if (n) std::memcpy(out.data() + kMavlinkHeaderSize, payload.data(), n);
  const std::uint16_t crc = frame_crc(out.subspan(1, kMavlinkHeaderSize - 1 + n), info->crc_extra);
  out[kMavlinkHeaderSize + n] = static_cast<std::uint8_t>(crc & 0xFF);
  out[kMavlinkHeaderSize + n + 1] = static_cast<std::uint8_t>(crc >> 8);
  return total;
}

void MavlinkParser::reset() {
  len_ = 0;
  consumed_ = 0;
  have_last_ = false;
}

void MavlinkParser::abandon() {
  if (consumed_) {
    drop_front(consumed_);
    consumed_ = 0;
  }
  if (len_ == 0) return;
  ++counters_.abandoned;
  drop_front(1);
}

void MavlinkParser::push(std::uint8_t byte) {
  if (consumed_) {
    drop_front(consumed_);
    consumed_ = 0;
  }
  if (len_ == 0 && byte != kMavlinkStx) {
    ++counters_.discarded_bytes;
    return;
  }
  if (len_ == buf_.size()) drop_front(1);  // cannot happen: scan resolves at the frame size
  buf_[len_++] = byte;
}

bool MavlinkParser::next(MavlinkFrameView& frame) {
  if (consumed_) {
    drop_front(consumed_);
    consumed_ = 0;
  }
  while (len_ > 0) {
    std::size_t size = 0;
    switch (scan(frame, size)) {
      case Scan::kNeedMore:
        return false;
      case Scan::kFrame:
        ++counters_.frames;
        track_sequence(frame.header);
        consumed_ = size;
        return true;
      case Scan::kReject:
        drop_front(1);
        break;
    }
  }
  return false;
}

MavlinkParser::Scan MavlinkParser::scan(MavlinkFrameView& frame, std::size_t& frame_size) {
  if (len_ < 3) return Scan::kNeedMore;
  const std::uint8_t incompat = buf_[2];
  if ((incompat & ~kMavlinkIncompatSigned) != 0) {
    ++counters_.bad_incompat_flags;
    return Scan::kReject;
  }
  if (len_ < kMavlinkHeaderSize) return Scan::kNeedMore;
  const std::uint32_t msgid = buf_[7] | (static_cast<std::uint32_t>(buf_[8]) << 8) |
                              (static_cast<std::uint32_t>(buf_[9]) << 16);
  const MavlinkMessageInfo* info = mavlink_message_info(msgid);
  if (!info) {
    ++counters_.unknown_messages;
    return Scan::kReject;
  }
  const std::size_t n = buf_[1];
  const bool is_signed = (incompat & kMavlinkIncompatSigned) != 0;
  const std::size_t total =
      kMavlinkHeaderSize + n + kMavlinkChecksumSize + (is_signed ? kMavlinkSignatureSize : 0);
  if (len_ < total) return Scan::kNeedMore;
  const std::uint16_t expected = frame_crc(
      std::span<const std::uint8_t>(buf_.data() + 1, kMavlinkHeaderSize - 1 + n), info->crc_extra);
  const std::uint16_t got = buf_[kMavlinkHeaderSize + n] |
                            static_cast<std::uint16_t>(buf_[kMavlinkHeaderSize + n + 1] << 8);
  if (expected != got) {
    ++counters_.crc_errors;
    return Scan::kReject;
  }
  const std::size_t extended = std::max<std::size_t>(n, info->full_length);
  std::memset(payload_.data(), 0, extended);
  std::memcpy(payload_.data(), buf_.data() + kMavlinkHeaderSize, n);
  frame.header.incompat_flags = incompat;
  frame.header.compat_flags = buf_[3];
  frame.header.seq = buf_[4];
  frame.header.sysid = buf_[5];
  frame.header.compid = buf_[6];
  frame.header.msgid = msgid;
  frame.wire_length = static_cast<std::uint8_t>(n);
  frame.is_signed = is_signed;
  frame.payload = std::span<const std::uint8_t>(payload_.data(), extended);
  frame_size = total;
  return Scan::kFrame;
}

void MavlinkParser::track_sequence(const MavlinkHeader& h) {
  if (have_last_ && h.sysid == last_sysid_ && h.compid == last_compid_) {
    counters_.sequence_gaps += static_cast<std::uint8_t>(h.seq - last_seq_ - 1);
  }
  have_last_ = true;
  last_sysid_ = h.sysid;
  last_compid_ = h.compid;
  last_seq_ = h.seq;
}

void MavlinkParser::drop_front(std::size_t n) {
  n = std::min(n, len_);
  std::size_t skip = n;
  while (skip < len_ && buf_[skip] != kMavlinkStx) ++skip;
  counters_.discarded_bytes += skip - n;
  std::memmove(buf_.data(), buf_.data() + skip, len_ - skip);
  len_ -= skip;
}

}  // namespace loong::fcu
