// libFuzzer target: the CLI point parsers ("X,Y,Z" and "X,Y,Z;X,Y,Z;..."). Contract: finite
// points within the documented bounds, or a std::runtime_error.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "cli_io.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const Eigen::Vector3d p = loong::cli::parse_point(text, "--from");
    LOONG_FUZZ_CHECK(p.allFinite() && p.cwiseAbs().maxCoeff() <= 1e9);
  } catch (const std::runtime_error&) {
  }
  try {
    const auto pts = loong::cli::parse_point_list(text, "--waypoints");
    LOONG_FUZZ_CHECK(pts.size() <= loong::cli::kMaxPointListSize);
    for (const auto& p : pts) LOONG_FUZZ_CHECK(p.allFinite() && p.cwiseAbs().maxCoeff() <= 1e9);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
