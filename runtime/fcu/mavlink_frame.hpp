#pragma once
// MAVLink 2 framing (no MAVLink 1, no signing keys):
//
//   0xFD len incompat compat seq sysid compid msgid(3, LE) payload(len) crc(2, LE) [signature 13]
//
// The checksum is CRC-16/MCRF4XX over len..payload followed by the message's CRC_EXTRA byte
// (a hash of its field names and types, so that two ends with different definitions of one id
// reject each other's frames). The sender strips trailing zero bytes of the payload (keeping
// at least one); the receiver zero-extends to the full length it knows, which is also how
// extension fields of newer definitions stay compatible.
//
// MavlinkParser works like MspParser: bytes in one at a time, a fixed buffer holding the
// candidate frame, re-scan from the candidate's second byte after any rejection. Frames are
// rejected for an unknown message id (no CRC_EXTRA to check them with), a CRC mismatch, or an
// incompatibility flag other than "signed". Signed frames are accepted with the signature
// skipped and flagged: this module holds no key to verify it.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace loong::fcu {

constexpr std::uint8_t kMavlinkStx = 0xFD;
constexpr std::size_t kMavlinkHeaderSize = 10;
constexpr std::size_t kMavlinkChecksumSize = 2;
constexpr std::size_t kMavlinkSignatureSize = 13;
constexpr std::size_t kMavlinkMaxPayload = 255;
constexpr std::size_t kMavlinkMaxFrameSize =
    kMavlinkHeaderSize + kMavlinkMaxPayload + kMavlinkChecksumSize + kMavlinkSignatureSize;
constexpr std::uint8_t kMavlinkIncompatSigned = 0x01;

struct MavlinkMessageInfo {
  std::uint32_t id;
  std::uint8_t crc_extra;
  std::uint8_t base_length;  // fields of MAVLink 1
  std::uint8_t full_length;  // with the MAVLink 2 extension fields this module knows
  const char* name;
};

// The messages this module knows; nullptr for any other id.
const MavlinkMessageInfo* mavlink_message_info(std::uint32_t id);

struct MavlinkHeader {
  std::uint8_t incompat_flags = 0;
  std::uint8_t compat_flags = 0;
  std::uint8_t seq = 0;
  std::uint8_t sysid = 0;
  std::uint8_t compid = 0;
  std::uint32_t msgid = 0;
  bool operator==(const MavlinkHeader&) const = default;
};

// Writes one unsigned frame of a known message: `payload` is its full-length payload (trailing
// zeros are stripped here). Returns the frame size, or 0 for an unknown id, a payload longer
// than 255 bytes, a message id over 24 bits, incompat flags set, or a too small `out`.
std::size_t encode_mavlink_frame(const MavlinkHeader& header, std::span<const std::uint8_t> payload,
                                 std::span<std::uint8_t> out);

struct MavlinkFrameView {
  MavlinkHeader header;
  std::uint8_t wire_length = 0;  // payload bytes on the wire (after truncation)
  bool is_signed = false;        // signature present (not verified)
  // Zero-extended to max(wire_length, the message's full_length); valid until the next call.
  std::span<const std::uint8_t> payload;
};

struct MavlinkParserCounters {
  std::uint64_t frames = 0;
  std::uint64_t crc_errors = 0;
  std::uint64_t unknown_messages = 0;
  std::uint64_t bad_incompat_flags = 0;
  std::uint64_t discarded_bytes = 0;
  std::uint64_t abandoned = 0;
  std::uint64_t sequence_gaps = 0;  // frames lost between two accepted frames of one sender
};

class MavlinkParser {
 public:
  void push(std::uint8_t byte);
  bool next(MavlinkFrameView& frame);

  template <class OnFrame>
  void feed(std::span<const std::uint8_t> bytes, OnFrame&& on_frame) {
    MavlinkFrameView frame;
    for (std::uint8_t b : bytes) {
      push(b);
      while (next(frame)) on_frame(frame);
    }
  }

  // See MspParser::abandon.
  void abandon();
  void reset();
  const MavlinkParserCounters& counters() const { return counters_; }

 private:
  enum class Scan { kNeedMore, kFrame, kReject };
  Scan scan(MavlinkFrameView& frame, std::size_t& frame_size);
  void drop_front(std::size_t n);
  void track_sequence(const MavlinkHeader& h);

  std::array<std::uint8_t, kMavlinkMaxFrameSize> buf_{};
  std::array<std::uint8_t, kMavlinkMaxPayload> payload_{};
  std::size_t len_ = 0;
  std::size_t consumed_ = 0;
  // Last sequence number per (sysid, compid) is too much state for a link with one peer:
  // the gap counter follows the most recent sender only.
  bool have_last_ = false;
  std::uint8_t last_sysid_ = 0, last_compid_ = 0, last_seq_ = 0;
  MavlinkParserCounters counters_;
};

}  // namespace loong::fcu
