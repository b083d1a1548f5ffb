// libFuzzer target: the PCD reader (from memory). Contract: a cloud of finite points whose count
// plus the dropped non-finite ones is the declared POINTS, or a std::runtime_error.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "fuzz_check.hpp"
#include "sim/pcd.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    loong::sim::PcdLoadReport rep;
    const auto pts = loong::sim::parse_pcd(bytes, "fuzz.pcd", rep);
    LOONG_FUZZ_CHECK(pts.size() + rep.dropped_non_finite == rep.declared_points);
    LOONG_FUZZ_CHECK(pts.size() <= size);
    for (const auto& p : pts) LOONG_FUZZ_CHECK(p.allFinite());
  } catch (const std::runtime_error&) {
  }
  return 0;
}
