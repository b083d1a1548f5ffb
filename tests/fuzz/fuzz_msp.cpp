// libFuzzer target (the FCU link's MSP reader): arbitrary bytes into MspParser and every MSP
// payload decoder. The first input byte picks the parser's payload limit and where abandon() is
// called, so size limits and resync are fuzzed too. A broken invariant aborts (LOONG_FUZZ_CHECK;
// libFuzzer keeps the input).
#include <cstddef>
#include <cstdint>

#include "fuzz_check.hpp"

#include "fcu/msp_frame.hpp"
#include "fcu/msp_messages.hpp"

using namespace loong::fcu;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t max_payload = 1 + (static_cast<std::size_t>(data[0]) * 5);
  MspParser parser(max_payload);
  const std::size_t abandon_at = size > 1 ? data[1] % size : 0;
  MspFrameView f;
  for (std::size_t i = 2; i < size; ++i) {
    parser.push(data[i]);
    if (i == abandon_at) parser.abandon();
    while (parser.next(f)) {
      LOONG_FUZZ_CHECK(f.payload.size() <= parser.max_payload());
      LOONG_FUZZ_CHECK(f.version != MspVersion::kV1 || f.command <= 0xFF);
      MspApiVersion a;
      MspStatus s;
      MspRawImu imu;
      MspRc rc;
      MspAttitude att;
      MspMotors m;
      decode_api_version(f.payload, a);
      decode_status(f.payload, s);
      decode_raw_imu(f.payload, imu);
      LOONG_FUZZ_CHECK(!decode_rc_channels(f.payload, rc) || rc.count <= msp::kMaxRcChannels);
      decode_attitude(f.payload, att);
      decode_set_motor(f.payload, m);
    }
  }
  return 0;
}
