#pragma once
// MSP (MultiWii Serial Protocol) framing, v1 and v2, both directions, as Betaflight speaks it:
//
//   v1:        '$' 'M' dir  size  cmd              payload  xor(size, cmd, payload)
//   v1 jumbo:  '$' 'M' dir  0xFF  cmd  len_lo len_hi payload  xor(0xFF, cmd, len, payload)
//   v2:        '$' 'X' dir  flags cmd_lo cmd_hi len_lo len_hi payload  crc8_dvb_s2(flags..payload)
//
// dir is '<' (request, to the FCU), '>' (reply, from the FCU) or '!' (error reply: the FCU
// does not know the command). v1 commands are 0..255; Betaflight's "v2 inside v1" tunnel
// (v1 cmd 255) is not used here: a link that needs ids > 255 speaks v2.
//
// MspParser takes bytes one at a time and yields whole, checked frames. It keeps the bytes of
// the candidate frame in a fixed buffer, so a rejected candidate (bad checksum, a length over
// the configured maximum, a bad header byte) is re-scanned from its second byte: a corrupted
// length field never swallows the valid frame behind it.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace loong::fcu {

enum class MspVersion : std::uint8_t { kV1, kV2 };
enum class MspDirection : std::uint8_t { kRequest = '<', kReply = '>', kError = '!' };

// Largest payload the parser's fixed buffer holds; MspParser's max_payload may be smaller.
constexpr std::size_t kMspPayloadCapacity = 1024;
// Betaflight's input buffer is 192 bytes and every message of this module is far below 255.
constexpr std::size_t kMspDefaultMaxPayload = 255;
constexpr std::size_t kMspV1HeaderSize = 5;       // '$' 'M' dir size cmd
constexpr std::size_t kMspV1JumboHeaderSize = 7;  // + 16-bit length
constexpr std::size_t kMspV2HeaderSize = 8;       // '$' 'X' dir flags cmd(2) len(2)
constexpr std::size_t kMspMaxFrameSize = kMspV2HeaderSize + kMspPayloadCapacity + 1;

struct MspFrameView {
  MspVersion version = MspVersion::kV1;
  MspDirection direction = MspDirection::kRequest;
  std::uint8_t flags = 0;  // v2 only
  std::uint16_t command = 0;
  std::span<const std::uint8_t> payload;  // valid until the parser's next call
};

// Writes one frame into `out`; returns its size, or 0 if the command does not fit the version
// (v1: 0..255), the payload is over kMspPayloadCapacity, or `out` is too small. v1 payloads of
// 255 bytes and more are written as jumbo frames.
std::size_t encode_msp_frame(MspVersion version, MspDirection direction, std::uint16_t command,
                             std::span<const std::uint8_t> payload, std::span<std::uint8_t> out,
                             std::uint8_t flags = 0);

struct MspParserCounters {
  std::uint64_t frames = 0;           // valid frames delivered
  std::uint64_t checksum_errors = 0;  // complete frames whose checksum did not match
  std::uint64_t oversize = 0;         // headers announcing more than max_payload
  std::uint64_t bad_header = 0;       // '$' followed by a byte that is no MSP header
  std::uint64_t discarded_bytes = 0;  // bytes skipped while looking for '$'
  std::uint64_t abandoned = 0;        // candidates given up by abandon()
};

class MspParser {
 public:
  // max_payload is clamped to kMspPayloadCapacity.
  explicit MspParser(std::size_t max_payload = kMspDefaultMaxPayload);

  // Feeds one byte. Then call next() until it returns false.
  void push(std::uint8_t byte);
  // The next complete, checked frame in what was pushed; its payload stays valid until the
  // next push() or next().
  bool next(MspFrameView& frame);

  // Feeds bytes and calls on_frame(const MspFrameView&) for each frame.
  template <class OnFrame>
  void feed(std::span<const std::uint8_t> bytes, OnFrame&& on_frame) {
    MspFrameView frame;
    for (std::uint8_t b : bytes) {
      push(b);
      while (next(frame)) on_frame(frame);
    }
  }

  // Gives up the frame being assembled (the line went quiet mid-frame) and re-scans what it
  // held: a cut frame whose length field swallowed a whole frame behind it releases it.
  void abandon();
  void reset();
  const MspParserCounters& counters() const { return counters_; }
  std::size_t max_payload() const { return max_payload_; }

 private:
  enum class Scan { kNeedMore, kFrame, kReject };
  Scan scan(MspFrameView& frame, std::size_t& frame_size);
  void drop_front(std::size_t n);  // and skip to the next '$'

  std::size_t max_payload_;
  std::array<std::uint8_t, kMspMaxFrameSize> buf_{};
  std::size_t len_ = 0;
  std::size_t consumed_ = 0;  // size of the frame handed out by the last next(), dropped lazily
  MspParserCounters counters_;
};

}  // namespace loong::fcu
