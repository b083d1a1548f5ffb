// libFuzzer target (the FCU link's MAVLink reader): arbitrary bytes into MavlinkParser and every
// MAVLink payload decoder; also re-encodes each decoded frame, which must parse back to the same
// header.
#include <cstddef>
#include <cstdint>

#include "fuzz_check.hpp"

#include "fcu/mavlink_frame.hpp"
#include "fcu/mavlink_messages.hpp"

using namespace loong::fcu;

namespace {

template <class M>
void decode_as(const MavlinkFrameView& f) {
  M m;
  LOONG_FUZZ_CHECK(decode_payload(f.payload, m));  // payloads are zero-extended
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  MavlinkParser parser;
  const std::size_t abandon_at = size > 0 ? data[0] % (size + 1) : 0;
  MavlinkFrameView f;
  for (std::size_t i = 0; i < size; ++i) {
    parser.push(data[i]);
    if (i == abandon_at) parser.abandon();
    while (parser.next(f)) {
      const MavlinkMessageInfo* info = mavlink_message_info(f.header.msgid);
      LOONG_FUZZ_CHECK(info && f.payload.size() >= info->full_length);
      switch (f.header.msgid) {
        case MavHeartbeat::kId:
          decode_as<MavHeartbeat>(f);
          break;
        case MavAttitude::kId:
          decode_as<MavAttitude>(f);
          break;
        case MavCommandLong::kId:
          decode_as<MavCommandLong>(f);
          break;
        case MavCommandAck::kId:
          decode_as<MavCommandAck>(f);
          break;
        case MavSetAttitudeTarget::kId:
          decode_as<MavSetAttitudeTarget>(f);
          break;
        default:
          LOONG_FUZZ_CHECK(false);  // the parser delivers known ids only
      }
      if (!f.is_signed) {
        std::uint8_t frame[kMavlinkMaxFrameSize];
        MavlinkHeader h = f.header;
        const std::size_t n = encode_mavlink_frame(h, f.payload, frame);
        LOONG_FUZZ_CHECK(n > 0);
        MavlinkParser again;
        MavlinkFrameView g;
        bool found = false;
        for (std::size_t k = 0; k < n; ++k) {
          again.push(frame[k]);
          while (again.next(g)) found = found || g.header == h;
        }
        LOONG_FUZZ_CHECK(found);
      }
    }
  }
  return 0;
}
