// MSP framing: byte-exact frames worked out by hand from the protocol description, the parser
// on v1/v2/jumbo/error frames, size limits, resync after every truncation and single-bit flip.
#include "fcu/msp_frame.hpp"

#include <gtest/gtest.h>

#include <random>

#include "fcu_test_util.hpp"

namespace loong::fcu {
namespace {

using test::Bytes;
using test::bytes;
using test::hex;

Bytes encode(MspVersion v, MspDirection d, std::uint16_t cmd, const Bytes& payload,
             std::uint8_t flags = 0) {
  Bytes out(kMspMaxFrameSize);
  const std::size_t n = encode_msp_frame(v, d, cmd, payload, out, flags);
  out.resize(n);
  return out;
}

struct Parsed {
  MspVersion version;
  MspDirection direction;
  std::uint8_t flags;
  std::uint16_t command;
  Bytes payload;
  bool operator==(const Parsed&) const = default;
};

std::vector<Parsed> parse_all(MspParser& p, const Bytes& in) {
  std::vector<Parsed> out;
  p.feed(in, [&](const MspFrameView& f) {
    out.push_back(
        {f.version, f.direction, f.flags, f.command, Bytes(f.payload.begin(), f.payload.end())});
  });
  return out;
}

TEST(MspFrame, ApiVersionRequestV1IsByteExact) {
  // size 0, cmd 1, checksum 0 ^ 1 = 1.
  EXPECT_EQ(hex(encode(MspVersion::kV1, MspDirection::kRequest, 1, {})),
            hex(bytes({'$', 'M', '<', 0x00, 0x01, 0x01})));
}

TEST(MspFrame, ApiVersionReplyV1IsByteExact) {
  // Betaflight 4.4 answers protocol 0, API 1.45: checksum 3 ^ 1 ^ 0 ^ 1 ^ 45 = 0x2e.
  EXPECT_EQ(hex(encode(MspVersion::kV1, MspDirection::kReply, 1, bytes({0, 1, 45}))),
            hex(bytes({'$', 'M', '>', 0x03, 0x01, 0x00, 0x01, 0x2d, 0x2e})));
}

TEST(MspFrame, SetRawRcRequestV1IsByteExact) {
  // Channels 1500 1500 1000 1500 2000 1000 1000 1000 (AETR, AUX1 high), little-endian; XOR of
  // size 0x10, cmd 0xc8 and the payload is 0xd6.
  const Bytes payload = bytes({0xdc, 0x05, 0xdc, 0x05, 0xe8, 0x03, 0xdc, 0x05, 0xd0, 0x07, 0xe8,
                               0x03, 0xe8, 0x03, 0xe8, 0x03});
  Bytes expected = bytes({'$', 'M', '<', 0x10, 0xc8});
  expected.insert(expected.end(), payload.begin(), payload.end());
  expected.push_back(0xd6);
  EXPECT_EQ(hex(encode(MspVersion::kV1, MspDirection::kRequest, 200, payload)), hex(expected));
}

TEST(MspFrame, ApiVersionRequestV2IsByteExact) {
  // CRC-8/DVB-S2 of 00 01 00 00 00 (flags, cmd, length), worked bit by bit: 0x45.
  EXPECT_EQ(hex(encode(MspVersion::kV2, MspDirection::kRequest, 1, {})),
            hex(bytes({'$', 'X', '<', 0x00, 0x01, 0x00, 0x00, 0x00, 0x45})));
}

TEST(MspFrame, V1RejectsCommandAbove255AndTooSmallBuffer) {
  Bytes out(64);
  EXPECT_EQ(encode_msp_frame(MspVersion::kV1, MspDirection::kRequest, 256, {}, out), 0u);
  Bytes tiny(5);
  EXPECT_EQ(encode_msp_frame(MspVersion::kV1, MspDirection::kRequest, 1, {}, tiny), 0u);
  EXPECT_EQ(encode_msp_frame(MspVersion::kV2, MspDirection::kRequest, 0x1234, {}, out), 9u);
}

TEST(MspFrame, ParsesV1V2JumboAndErrorFrames) {
  MspParser p(1024);
  Bytes big(300);
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<std::uint8_t>(i * 7);
  Bytes stream;
  const auto add = [&](const Bytes& f) { stream.insert(stream.end(), f.begin(), f.end()); };
  add(encode(MspVersion::kV1, MspDirection::kReply, 108, bytes({1, 2, 3, 4, 5, 6})));
  add(bytes({0x00, 0x24, 0x4d}));  // garbage, including a '$' that starts no frame
  add(encode(MspVersion::kV2, MspDirection::kRequest, 0x3003, bytes({9, 8}), 0x01));
  add(encode(MspVersion::kV1, MspDirection::kReply, 105, big));  // jumbo
  add(encode(MspVersion::kV1, MspDirection::kError, 214, {}));
  const auto frames = parse_all(p, stream);
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_EQ(frames[0],
            (Parsed{MspVersion::kV1, MspDirection::kReply, 0, 108, bytes({1, 2, 3, 4, 5, 6})}));
  EXPECT_EQ(frames[1], (Parsed{MspVersion::kV2, MspDirection::kRequest, 1, 0x3003, bytes({9, 8})}));
  EXPECT_EQ(frames[2], (Parsed{MspVersion::kV1, MspDirection::kReply, 0, 105, big}));
  EXPECT_EQ(frames[3], (Parsed{MspVersion::kV1, MspDirection::kError, 0, 214, {}}));
  EXPECT_EQ(p.counters().frames, 4u);
  EXPECT_EQ(p.counters().checksum_errors, 0u);
  EXPECT_GE(p.counters().bad_header, 1u);  // the stray "$M" followed by '$'
}

TEST(MspFrame, JumboHeaderLayout) {
  const Bytes f = encode(MspVersion::kV1, MspDirection::kReply, 7, Bytes(300, 0xAA));
  ASSERT_EQ(f.size(), 7u + 300u + 1u);
  EXPECT_EQ(f[3], 0xFF);
  EXPECT_EQ(f[4], 7);
  EXPECT_EQ(f[5], 300 & 0xFF);
  EXPECT_EQ(f[6], 300 >> 8);
}

TEST(MspFrame, OversizeIsRejectedCountedAndResynced) {
  MspParser p(64);
  Bytes stream = encode(MspVersion::kV2, MspDirection::kRequest, 200, Bytes(100, 0x11));
  const Bytes good = encode(MspVersion::kV1, MspDirection::kRequest, 101, {});
  stream.insert(stream.end(), good.begin(), good.end());
  const auto frames = parse_all(p, stream);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].command, 101);
  EXPECT_EQ(p.counters().oversize, 1u);
}

TEST(MspFrame, ChecksumErrorIsCounted) {
  MspParser p;
  Bytes f = encode(MspVersion::kV1, MspDirection::kReply, 108, bytes({1, 2, 3, 4, 5, 6}));
  f.back() ^= 0x01;
  EXPECT_TRUE(parse_all(p, f).empty());
  EXPECT_EQ(p.counters().checksum_errors, 1u);
}

// The frames the corruption tests start from: each version, with and without payload.
std::vector<Bytes> sample_frames() {
  return {encode(MspVersion::kV1, MspDirection::kRequest, 1, {}),
          encode(MspVersion::kV1, MspDirection::kReply, 108, bytes({0x10, 0xff, 0xf0, 0x00, 3, 0})),
          encode(MspVersion::kV1, MspDirection::kRequest, 200,
                 bytes({0xdc, 0x05, 0xdc, 0x05, 0xe8, 0x03, 0xdc, 0x05})),
          encode(MspVersion::kV2, MspDirection::kRequest, 101, {}),
          encode(MspVersion::kV2, MspDirection::kReply, 102,
                 bytes({1, 0, 2, 0, 3, 0, 4, 0, 5, 0, 6, 0, 7, 0, 8, 0, 9, 0}))};
}

TEST(MspFrame, EveryTruncationIsDroppedAndTheNextFrameRecovered) {
  const Bytes next = encode(MspVersion::kV1, MspDirection::kReply, 105, bytes({0xdc, 0x05}));
  const Parsed expected{MspVersion::kV1, MspDirection::kReply, 0, 105, bytes({0xdc, 0x05})};
  for (const Bytes& f : sample_frames()) {
    for (std::size_t k = 0; k < f.size(); ++k) {
      MspParser p;
      Bytes stream(f.begin(), f.begin() + static_cast<std::ptrdiff_t>(k));
      stream.insert(stream.end(), next.begin(), next.end());
      // A cut frame can announce a length that swallows `next`; the bytes that follow on a
      // live link complete that candidate, it fails its check and `next` is found by the
      // re-scan. Zeros stand for that traffic (no '$', so they start no frame).
      stream.insert(stream.end(), kMspDefaultMaxPayload + kMspV2HeaderSize + 1, 0x00);
      const auto frames = parse_all(p, stream);
      ASSERT_EQ(frames.size(), 1u) << "frame " << hex(f) << " cut at " << k;
      EXPECT_EQ(frames[0], expected) << "frame " << hex(f) << " cut at " << k;
    }
  }
}

TEST(MspFrame, EverySingleBitFlipIsRejectedAndTheNextFrameRecovered) {
  const Bytes next = encode(MspVersion::kV2, MspDirection::kReply, 105, bytes({0xdc, 0x05}));
  const Parsed expected{MspVersion::kV2, MspDirection::kReply, 0, 105, bytes({0xdc, 0x05})};
  for (const Bytes& f : sample_frames()) {
    MspParser clean;
    const auto original = parse_all(clean, f);
    ASSERT_EQ(original.size(), 1u);
    for (std::size_t i = 0; i < f.size() * 8; ++i) {
      Bytes stream = f;
      stream[i / 8] ^= static_cast<std::uint8_t>(1u << (i % 8));
      stream.insert(stream.end(), next.begin(), next.end());
      stream.insert(stream.end(), kMspDefaultMaxPayload + kMspV2HeaderSize + 1, 0x00);
      MspParser p;
      auto frames = parse_all(p, stream);
      ASSERT_FALSE(frames.empty()) << hex(f) << " bit " << i;
      EXPECT_EQ(frames.back(), expected) << hex(f) << " bit " << i;
      frames.pop_back();
      if (i / 8 == 2) {
        // The direction byte is outside both checksums by the protocol's design: '<' (0x3c)
        // and '>' (0x3e) are one bit apart. The frame may come through with the other
        // direction, but with its command and payload intact.
        for (const auto& fr : frames) {
          EXPECT_EQ(fr.command, original[0].command);
          EXPECT_EQ(fr.payload, original[0].payload);
          EXPECT_NE(fr.direction, original[0].direction);
        }
      } else {
        EXPECT_TRUE(frames.empty()) << hex(f) << " bit " << i << " let a corrupt frame through";
      }
    }
  }
}

TEST(MspFrame, AbandonReleasesAFrameHeldBehindAStaleCandidate) {
  // "$M<" cut after its header, then a whole frame: the cut header reads '$' 'M' of the next
  // frame as its size and command. With no more bytes coming, abandon() (called by a link
  // when the line has been quiet) re-scans and delivers the held frame.
  MspParser p;
  Bytes stream = bytes({'$', 'M', '<'});
  const Bytes next = encode(MspVersion::kV1, MspDirection::kReply, 105, bytes({0xdc, 0x05}));
  stream.insert(stream.end(), next.begin(), next.end());
  EXPECT_TRUE(parse_all(p, stream).empty());
  p.abandon();
  MspFrameView f;
  ASSERT_TRUE(p.next(f));
  EXPECT_EQ(f.command, 105);
  EXPECT_EQ(p.counters().abandoned, 1u);
  EXPECT_FALSE(p.next(f));
}

TEST(MspFrame, RandomBytesNeverCrashAndEmbeddedFramesSurvive) {
  std::mt19937 rng(15);
  std::uniform_int_distribution<int> byte(0, 255);
  MspParser p(512);
  const Bytes good = encode(MspVersion::kV2, MspDirection::kReply, 108, bytes({1, 2, 3, 4, 5, 6}));
  std::size_t good_frames = 0;
  for (int round = 0; round < 200; ++round) {
    Bytes noise(static_cast<std::size_t>(byte(rng)) * 4);
    for (auto& b : noise) b = static_cast<std::uint8_t>(byte(rng));
    // After noise, a frame-sized run of non-'$' bytes flushes any candidate the noise left.
    Bytes stream = noise;
    stream.insert(stream.end(), 520, 0x00);
    stream.insert(stream.end(), good.begin(), good.end());
    for (const auto& f : parse_all(p, stream)) {
      if (f.command == 108 && f.version == MspVersion::kV2 &&
          f.payload == bytes({1, 2, 3, 4, 5, 6}))
        ++good_frames;
    }
  }
  EXPECT_EQ(good_frames, 200u);
}

}  // namespace
}  // namespace loong::fcu
