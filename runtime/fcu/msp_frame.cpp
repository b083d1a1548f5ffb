#include "fcu/msp_frame.hpp"

#include <algorithm>
#include <cstring>

#include "fcu/crc.hpp"

namespace loong::fcu {
namespace {

constexpr std::uint8_t kStart = '$';
constexpr std::uint8_t kV1Marker = 'M';
constexpr std::uint8_t kV2Marker = 'X';
constexpr std::uint8_t kJumboSize = 0xFF;

bool valid_direction(std::uint8_t b) {
  return b == '<' || b == '>' || b == '!';
}

std::uint8_t xor_checksum(std::span<const std::uint8_t> bytes) {
  std::uint8_t x = 0;
  for (std::uint8_t b : bytes) x ^= b;
  return x;
}

}  // namespace

std::size_t encode_msp_frame(MspVersion version, MspDirection direction, std::uint16_t command,
                             std::span<const std::uint8_t> payload, std::span<std::uint8_t> out,
                             std::uint8_t flags) {
  if (payload.size() > kMspPayloadCapacity) return 0;
  const auto n = static_cast<std::uint16_t>(payload.size());
  std::size_t header = 0;
  if (version == MspVersion::kV1) {
    if (command > 0xFF) return 0;
    const bool jumbo = n >= kJumboSize;
    header = jumbo ? kMspV1JumboHeaderSize : kMspV1HeaderSize;
    if (out.size() < header + n + 1) return 0;
    out[0] = kStart;
    out[1] = kV1Marker;
    out[2] = static_cast<std::uint8_t>(direction);
    out[3] = jumbo ? kJumboSize : static_cast<std::uint8_t>(n);
    out[4] = static_cast<std::uint8_t>(command);
    if (jumbo) {
      out[5] = static_cast<std::uint8_t>(n & 0xFF);
      out[6] = static_cast<std::uint8_t>(n >> 8);
    }
    if (n) std::memcpy(out.data() + header, payload.data(), n);
    out[header + n] = xor_checksum(out.subspan(3, header - 3 + n));
  } else {
    header = kMspV2HeaderSize;
    if (out.size() < header + n + 1) return 0;
    out[0] = kStart;
    out[1] = kV2Marker;
    out[2] = static_cast<std::uint8_t>(direction);
    out[3] = flags;
    out[4] = static_cast<std::uint8_t>(command & 0xFF);
    out[5] = static_cast<std::uint8_t>(command >> 8);
    out[6] = static_cast<std::uint8_t>(n & 0xFF);
    out[7] = static_cast<std::uint8_t>(n >> 8);
    if (n) std::memcpy(out.data() + header, payload.data(), n);
    out[header + n] = crc8_dvb_s2(out.subspan(3, header - 3 + n));
  }
  return header + n + 1;
}

MspParser::MspParser(std::size_t max_payload)
    : max_payload_(std::min(max_payload, kMspPayloadCapacity)) {}

void MspParser::reset() {
  len_ = 0;
  consumed_ = 0;
}

void MspParser::abandon() {
  if (consumed_) {
    drop_front(consumed_);
    consumed_ = 0;
  }
  if (len_ == 0) return;
  ++counters_.abandoned;
  drop_front(1);
}

void MspParser::push(std::uint8_t byte) {
  if (consumed_) {
    drop_front(consumed_);
    consumed_ = 0;
  }
  if (len_ == 0 && byte != kStart) {
    ++counters_.discarded_bytes;
    return;
  }
  // scan() resolves a candidate as soon as its announced size is reached, and that size is at
  // most kMspMaxFrameSize, so the buffer cannot be full here; guard anyway.
  if (len_ == buf_.size()) drop_front(1);
  buf_[len_++] = byte;
}

bool MspParser::next(MspFrameView& frame) {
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
        consumed_ = size;
        return true;
      case Scan::kReject:
        drop_front(1);  // re-scan from the byte after this candidate's '$'
        break;
    }
  }
  return false;
}

MspParser::Scan MspParser::scan(MspFrameView& frame, std::size_t& frame_size) {
  // buf_[0] is always '$' (push and drop_front keep it so).
  if (len_ < 2) return Scan::kNeedMore;
  const std::uint8_t marker = buf_[1];
  if (marker != kV1Marker && marker != kV2Marker) {
    ++counters_.bad_header;
    return Scan::kReject;
  }
  if (len_ < 3) return Scan::kNeedMore;
  if (!valid_direction(buf_[2])) {
    ++counters_.bad_header;
    return Scan::kReject;
  }
  std::size_t header = 0;
  std::size_t payload = 0;
  if (marker == kV1Marker) {
    if (len_ < kMspV1HeaderSize) return Scan::kNeedMore;
    if (buf_[3] == kJumboSize) {
      if (len_ < kMspV1JumboHeaderSize) return Scan::kNeedMore;
      header = kMspV1JumboHeaderSize;
      payload = buf_[5] | (static_cast<std::size_t>(buf_[6]) << 8);
    } else {
      header = kMspV1HeaderSize;
      payload = buf_[3];
    }
  } else {
    if (len_ < kMspV2HeaderSize) return Scan::kNeedMore;
    header = kMspV2HeaderSize;
    payload = buf_[6] | (static_cast<std::size_t>(buf_[7]) << 8);
  }
  if (payload > max_payload_) {
    ++counters_.oversize;
    return Scan::kReject;
  }
  const std::size_t total = header + payload + 1;
  if (len_ < total) return Scan::kNeedMore;
  const std::span<const std::uint8_t> covered(buf_.data() + 3, header - 3 + payload);
  const std::uint8_t expected = marker == kV1Marker ? xor_checksum(covered) : crc8_dvb_s2(covered);
  if (expected != buf_[total - 1]) {
    ++counters_.checksum_errors;
    return Scan::kReject;
  }
  frame.version = marker == kV1Marker ? MspVersion::kV1 : MspVersion::kV2;
  frame.direction = static_cast<MspDirection>(buf_[2]);
  frame.flags = marker == kV2Marker ? buf_[3] : 0;
  frame.command =
      marker == kV1Marker ? buf_[4] : static_cast<std::uint16_t>(buf_[4] | (buf_[5] << 8));
  frame.payload = std::span<const std::uint8_t>(buf_.data() + header, payload);
  frame_size = total;
  return Scan::kFrame;
}

void MspParser::drop_front(std::size_t n) {
  n = std::min(n, len_);
  std::size_t skip = n;
  while (skip < len_ && buf_[skip] != kStart) ++skip;
  counters_.discarded_bytes += skip - n;
  std::memmove(buf_.data(), buf_.data() + skip, len_ - skip);
  len_ -= skip;
}

}  // namespace loong::fcu
