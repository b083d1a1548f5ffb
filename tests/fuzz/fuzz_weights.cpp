// libFuzzer target: the time-allocation weights reader (from memory). Contract: a network whose
// sizes match the header, or a std::runtime_error.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "fuzz_check.hpp"
#include "trajectory/time_allocation_weights.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    const auto net = loong::trajectory::parse_time_allocation_weights(bytes, "fuzz.bin");
    LOONG_FUZZ_CHECK(net.max_segments() >= 1 && net.hidden() >= 1);
    LOONG_FUZZ_CHECK(
        32 + 4 * (2 * std::size_t(net.num_inputs()) + std::size_t(net.num_parameters())) == size);
    LOONG_FUZZ_CHECK(net.parameters().allFinite());
  } catch (const std::runtime_error&) {
  }
  return 0;
}
