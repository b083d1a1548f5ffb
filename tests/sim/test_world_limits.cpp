// Memory of a procedural world is bounded by what the spec asks (trees), not by its area: the
// largest single heap allocation while building a huge, empty or sparse forest stays small.
// The binary replaces the global operator new to record that largest allocation.
// The replacement operator delete frees what the replacement operator new mallocs; GCC cannot
// see that they pair when it inlines them.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "sim/cylinder_world.hpp"
#include "sim/procedural_worlds.hpp"
#include "sim/world_spec.hpp"

namespace {
std::atomic<std::size_t> g_largest{0};
}  // namespace

void* operator new(std::size_t n) {
  std::size_t seen = g_largest.load();
  while (n > seen && !g_largest.compare_exchange_weak(seen, n)) {
  }
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  return operator new(n);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

namespace {

using namespace loong::sim;

// Builds the world of `spec` and returns the largest single allocation made meanwhile.
std::size_t largest_allocation(const std::string& spec, std::size_t* trees) {
  g_largest = 0;
  const auto w = make_world(spec);
  *trees = dynamic_cast<const CylinderWorld&>(*w).cylinders().size();
  return g_largest.load();
}

// A 3 km square with no trees, or one thin tree: the placement grid used to have one cell per
// (2 r + gap)^2 = 1 m^2, 8.6 million cells (207 MB) in one allocation.
TEST(WorldLimits, SparseHugeForestAllocatesByTreesNotArea) {
  std::size_t trees = 0;
  EXPECT_LT(largest_allocation("forest:seed=1,density=0,size=3000x3000,radius=0.01-0.01", &trees),
            std::size_t(1) << 20);
  EXPECT_EQ(trees, 0u);
  EXPECT_LT(
      largest_allocation("forest:seed=1,density=1e-6,size=3000x3000,radius=0.01-0.01", &trees),
      std::size_t(1) << 20);
  EXPECT_EQ(trees, 9u);  // llround(1e-6 * 9e6)
}

// The grid only speeds up the gap check, so the forest is the one of plain dart throwing with
// the same random draws and a check against every tree placed so far (an O(n^2) oracle).
std::vector<Cylinder> brute_force_forest(const ForestParams& p) {
  std::mt19937_64 rng(p.seed);
  auto uniform = [&rng](double a, double b) {
    const double u = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
    return a + (b - a) * u;
  };
  const auto target = static_cast<std::size_t>(std::llround(p.density * p.size_x * p.size_y));
  std::vector<Cylinder> trees;
  std::size_t failures = 0;
  while (trees.size() < target && failures < 200 + 50 * target) {
    Cylinder c;
    c.radius = uniform(p.radius_min, p.radius_max);
    c.center = {uniform(-0.5 * p.size_x + c.radius, 0.5 * p.size_x - c.radius),
                uniform(-0.5 * p.size_y + p.end_margin_y + c.radius,
                        0.5 * p.size_y - p.end_margin_y - c.radius)};
    c.z_min = 0.0;
    c.z_max = uniform(p.height_min, p.height_max);
    bool ok = true;
    for (const Cylinder& t : trees)
      if ((t.center - c.center).norm() < t.radius + c.radius + p.min_gap) ok = false;
    if (ok)
      trees.push_back(c);
    else
      ++failures;
  }
  return trees;
}

TEST(WorldLimits, ForestIsPlainDartThrowing) {
  for (const char* spec :
       {"forest:seed=1,size=60x60,height=4.5-5", "forest:seed=7,density=0.3",
        "forest:seed=3,density=0.001,size=2000x2000,radius=0.1-0.2", "time-critical:seed=2"}) {
    const WorldSpec s = parse_world_spec(spec);
    const auto got = generate_forest(s.forest);
    const auto want = brute_force_forest(s.forest);
    ASSERT_EQ(got.size(), want.size()) << spec;
    EXPECT_GT(got.size(), 0u) << spec;
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i].center, want[i].center) << spec << " tree " << i;
      EXPECT_EQ(got[i].radius, want[i].radius) << spec << " tree " << i;
      EXPECT_EQ(got[i].z_max, want[i].z_max) << spec << " tree " << i;
    }
  }
}

}  // namespace
