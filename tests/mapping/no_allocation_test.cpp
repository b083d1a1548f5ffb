// The hot paths (insert, recenter, box query with reserved output, A*, shortening) run every
// 10 ms control cycle and must not touch the heap after construction. This test replaces the
// global operator new to count allocations while they run.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "loong/mapping/astar_planner.hpp"
#include "loong/mapping/path_shortening.hpp"
#include "loong/mapping/sliding_voxel_map.hpp"
#include "mapping_test_oracles.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

// The replacement pair below is malloc/free on both sides; GCC cannot see that once it inlines
// them into callers and reports a false mismatched-new-delete.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

// Every replaceable (non-aligned) form, so that no allocation escapes the count and every
// pointer is freed by the same allocator that made it (ASan checks that).
namespace {
void* countedAlloc(std::size_t n) {
  ++g_allocations;
  return std::malloc(n ? n : 1);
}
}  // namespace

void* operator new(std::size_t n) {
  if (void* p = countedAlloc(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (void* p = countedAlloc(n)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  return countedAlloc(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return countedAlloc(n);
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
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}

namespace loong::mapping {
namespace {

TEST(NoAllocation, HotPathsDoNotAllocateAfterConstruction) {
  std::mt19937 rng(1);
  LocalMapConfig cfg;
  cfg.window_size = Eigen::Vector3d(6.0, 6.0, 2.0);
  cfg.staging_capacity = 500;  // below the scan's 800 points: the rest is inserted at once
  SlidingVoxelMap map(cfg);
  AStarConfig acfg;
  acfg.node_budget = 50000;
  AStarPlanner planner(map, acfg);
  PathShortener shortener(acfg.node_budget);
  const auto scan = testing::randomPointsInWindow(map, 800, rng);
  const auto ends = testing::randomPointsInWindow(map, 40, rng, 0.5);
  std::vector<Eigen::Vector3d> box_out;
  box_out.reserve(10000);

  const long before = g_allocations.load();
  std::size_t found = 0;
  for (int cycle = 0; cycle < 20; ++cycle) {
    map.recenter(Eigen::Vector3d(0.07 * cycle, -0.05 * cycle, 0.0));
    map.insert(scan);
    map.stage(scan);
    map.insertStaged(300);
    map.queryBox(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1), box_out);
    const AStarResult r = planner.search(ends[cycle], ends[cycle + 20]);
    if (!r.path.empty()) {
      shortener.shorten(map, r.path);
      ++found;
    }
  }
  const long during = g_allocations.load() - before;
  EXPECT_EQ(during, 0);
  EXPECT_GT(found, 10u);  // the loop really exercised A* and the shortener
  // Sanity: the counter works.
  std::vector<int>* v = new std::vector<int>(10);
  EXPECT_GT(g_allocations.load() - before, during);
  delete v;
}

}  // namespace
}  // namespace loong::mapping
