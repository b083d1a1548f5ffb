// libFuzzer target: the airframe reader. Contract: any byte string is either an Airframe that
// passed validate() or an AirframeError; nothing else escapes, nothing crashes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "airframe/airframe.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const loong::airframe::Airframe a = loong::airframe::parse_airframe(text, "fuzz.yaml");
    LOONG_FUZZ_CHECK(a.params.n_rotors() >= 1 &&
                     a.params.n_rotors() <= loong::airframe::kMaxRotors);
    LOONG_FUZZ_CHECK(a.mpcc.horizon >= 1 && a.mpcc.horizon <= 200);
    LOONG_FUZZ_CHECK(a.params.name.size() <= loong::airframe::kMaxNameLength);
    LOONG_FUZZ_CHECK(std::isfinite(a.params.mass) && a.params.mass > 0);
  } catch (const loong::airframe::AirframeError&) {
  }
  return 0;
}
