// libFuzzer target: the world-spec parser (`loong sim --world SPEC`). Contract: a spec or a
// std::invalid_argument; a parsed forest is within the tree bound, and small ones are built
// (their trees lie inside the area).
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fuzz_check.hpp"
#include "sim/procedural_worlds.hpp"
#include "sim/world_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string spec(reinterpret_cast<const char*>(data), size);
  try {
    const loong::sim::WorldSpec w = loong::sim::parse_world_spec(spec);
    if (w.kind != loong::sim::WorldSpec::Kind::forest) return 0;
    const double target = loong::sim::forest_tree_target(w.forest);
    LOONG_FUZZ_CHECK(target >= 0 && target <= double(loong::sim::kMaxForestTrees));
    if (target > 200) return 0;  // keep each run fast; the bound itself is checked above
    const auto trees = loong::sim::generate_forest(w.forest);
    LOONG_FUZZ_CHECK(double(trees.size()) <= target);
    for (const auto& t : trees) {
      LOONG_FUZZ_CHECK(std::fabs(t.center.x()) <= 0.5 * w.forest.size_x + 1e-9);
      LOONG_FUZZ_CHECK(std::fabs(t.center.y()) <= 0.5 * w.forest.size_y + 1e-9);
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
