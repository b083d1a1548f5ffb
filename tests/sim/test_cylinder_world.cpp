// Cylinder worlds (forest, time-critical): grid-accelerated queries equal brute force over all
// cylinders, and the generators respect their parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "sim/procedural_worlds.hpp"

namespace {

using namespace loong::sim;

std::optional<double> brute_ray(const CylinderWorld& w, const Eigen::Vector3d& o,
                                const Eigen::Vector3d& d, double range) {
  double best = std::numeric_limits<double>::infinity();
  if (w.has_ground_plane()) {
    if (o.z() <= 0) return 0.0;
    if (d.z() < 0) best = -o.z() / d.z();
  }
  for (const auto& c : w.cylinders())
    if (auto t = intersect_ray(c, o, d)) best = std::min(best, *t);
  if (best <= range) return best;
  return std::nullopt;
}

double brute_distance(const CylinderWorld& w, const Eigen::Vector3d& p) {
  double best =
      w.has_ground_plane() ? std::max(p.z(), 0.0) : std::numeric_limits<double>::infinity();
  for (const auto& c : w.cylinders()) best = std::min(best, distance_to(c, p));
  return best;
}

ForestParams small_forest(std::uint64_t seed) {
  ForestParams p;
  p.seed = seed;
  p.size_x = 30;
  p.size_y = 20;
  p.density = 0.15;
  p.radius_min = 0.1;
  p.radius_max = 0.6;
  p.height_min = 1.0;
  p.height_max = 5.0;
  p.min_gap = 0.5;
  return p;
}

TEST(CylinderWorld, RaycastEqualsBruteForce) {
  const auto w = make_forest_world(small_forest(11));
  ASSERT_GT(w->cylinders().size(), 50u);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  int hits = 0;
  for (int n = 0; n < 3000; ++n) {
    // Origins inside and outside the forest, some above the trees.
    const Eigen::Vector3d o(25 * u(rng), 18 * u(rng), 3 + 3 * u(rng));
    Eigen::Vector3d d(u(rng), u(rng), 0.4 * u(rng));
    if (n % 10 == 0) d = Eigen::Vector3d(u(rng), 0, 0);  // axis-aligned in y
    if (n % 10 == 1) d = Eigen::Vector3d(0, 0, -1);      // vertical
    if (d.norm() < 1e-6) continue;
    d.normalize();
    const double range = 40.0;
    const auto got = w->raycast(o, d, range);
    const auto want = brute_ray(*w, o, d, range);
    ASSERT_EQ(got.has_value(), want.has_value()) << "ray " << n;
    if (want) {
      ++hits;
      EXPECT_NEAR(*got, *want, 1e-9) << "ray " << n;
    }
  }
  EXPECT_GT(hits, 1000);
}

TEST(CylinderWorld, DistanceEqualsBruteForce) {
  const auto w = make_forest_world(small_forest(12));
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 0; n < 3000; ++n) {
    // Includes points far outside the grid and below ground.
    const double reach = n % 5 == 0 ? 80.0 : 17.0;
    const Eigen::Vector3d p(reach * u(rng), reach * u(rng), 3 + 4 * u(rng));
    EXPECT_NEAR(w->distance(p), brute_distance(*w, p), 1e-12) << "point " << n;
  }
}

TEST(CylinderWorld, BadCylinderAndBadQueriesAreRejected) {
  EXPECT_THROW(CylinderWorld({Cylinder{{0, 0}, -1.0, 0, 1}}, false, "x"), std::invalid_argument);
  EXPECT_THROW(CylinderWorld({Cylinder{{0, 0}, 1.0, 2, 1}}, false, "x"), std::invalid_argument);
  const CylinderWorld w({Cylinder{{0, 0}, 1.0, 0, 1}}, false, "one");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(w.raycast({nan, 0, 0}, {1, 0, 0}, 10), std::invalid_argument);
  EXPECT_THROW(w.raycast({0, 0, 0}, {2, 0, 0}, 10), std::invalid_argument);
  EXPECT_THROW(w.raycast({0, 0, 0}, {1, 0, 0}, -1), std::invalid_argument);
  EXPECT_THROW(w.distance({0, nan, 0}), std::invalid_argument);
}

TEST(Forest, RespectsParametersAndSeed) {
  const ForestParams p = small_forest(21);
  const auto trees = generate_forest(p);
  // Density reached (dart throwing has room at this density).
  EXPECT_EQ(trees.size(), static_cast<std::size_t>(std::llround(p.density * p.size_x * p.size_y)));
  for (std::size_t i = 0; i < trees.size(); ++i) {
    const auto& c = trees[i];
    EXPECT_GE(c.radius, p.radius_min);
    EXPECT_LE(c.radius, p.radius_max);
    EXPECT_GE(c.z_max, p.height_min);
    EXPECT_LE(c.z_max, p.height_max);
    EXPECT_EQ(c.z_min, 0.0);
    EXPECT_LE(std::abs(c.center.x()) + c.radius, 0.5 * p.size_x + 1e-12);
    EXPECT_LE(std::abs(c.center.y()) + c.radius, 0.5 * p.size_y + 1e-12);
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GE((c.center - trees[j].center).norm(),
                c.radius + trees[j].radius + p.min_gap - 1e-12);
  }
  const auto again = generate_forest(p);
  ASSERT_EQ(again.size(), trees.size());
  for (std::size_t i = 0; i < trees.size(); ++i) EXPECT_EQ(again[i].center, trees[i].center);
  const auto other = generate_forest(small_forest(22));
  EXPECT_NE(other.front().center, trees.front().center);
}

TEST(Forest, BadParametersNameTheProblem) {
  ForestParams p = small_forest(1);
  p.radius_min = 0.7;
  try {
    generate_forest(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("radius"), std::string::npos);
  }
  p = small_forest(1);
  p.density = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(generate_forest(p), std::invalid_argument);
}

TEST(TimeCritical, CorridorShapeAndClearEnds) {
  const auto w = make_time_critical_world(7);
  const auto b = w->bounds();
  EXPECT_GE(b.min().x(), -7.5);
  EXPECT_LE(b.max().x(), 7.5);
  EXPECT_GE(b.min().y(), -55.0);  // 5 m clear at each end of the 120 m field
  EXPECT_LE(b.max().y(), 55.0);
  EXPECT_EQ(b.max().z(), 4.0);
  // Dense: about 0.12 pillars per m^2 over 15 x 110 m.
  EXPECT_GT(w->cylinders().size(), 150u);
  // Start and goal of the scenario are free for a 0.2 m robot.
  EXPECT_FALSE(w->collides({0, -57, 1.5}, 0.2));
  EXPECT_FALSE(w->collides({0, 57, 1.5}, 0.2));
}

}  // namespace
