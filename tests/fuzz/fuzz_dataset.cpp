// libFuzzer target: the data-set cache reader of `loong train-timealloc --dataset`. Contract:
// samples of consistent sizes with finite values and positive durations, or a
// std::runtime_error.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "fuzz_check.hpp"
#include "trajectory/time_allocation_dataset_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto d = loong::trajectory::parse_time_allocation_dataset(text, "fuzz.txt", 1000);
    for (const auto& s : d) {
      const int k = s.problem.num_segments();
      LOONG_FUZZ_CHECK(k >= 1 && k <= loong::trajectory::kMaxDatasetSegments);
      LOONG_FUZZ_CHECK(s.durations.size() == k);
      LOONG_FUZZ_CHECK(s.problem.waypoints.allFinite() && s.durations.minCoeff() > 0.0);
      // Each sample used at least 2 bytes per value of the text.
      LOONG_FUZZ_CHECK(std::size_t(s.problem.waypoints.size()) <= size);
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
