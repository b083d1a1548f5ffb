// Ray-cylinder intersection against closed-form answers and a point-membership oracle.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sim/cylinder.hpp"

namespace {

using loong::sim::Cylinder;
using loong::sim::distance_to;
using loong::sim::intersect_ray;

const Cylinder kC{{5.0, 0.0}, 1.0, 0.0, 3.0};

TEST(RayCylinder, HeadOnSideHit) {
  const auto t = intersect_ray(kC, {0, 0, 1}, {1, 0, 0});
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 4.0, 1e-12);
}

TEST(RayCylinder, OffsetSideHitMatchesChordFormula) {
  // Ray y = 0.6 along +x: enters where (x - 5)^2 = 1 - 0.36, i.e. x = 5 - 0.8.
  const auto t = intersect_ray(kC, {0, 0.6, 2}, {1, 0, 0});
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 4.2, 1e-12);
}

TEST(RayCylinder, SlantedRayThroughSide) {
  // Direction (1, 0, 0.2)/|.|: side at x = 4 reached at parameter 4*|d|, z = 0.5 + 0.8 < 3.
  const Eigen::Vector3d d = Eigen::Vector3d(1, 0, 0.2).normalized();
  const auto t = intersect_ray(kC, {0, 0, 0.5}, d);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 4.0 * std::sqrt(1.04), 1e-12);
}

TEST(RayCylinder, TopCapFromAbove) {
  const auto t = intersect_ray(kC, {5.3, 0.2, 10}, {0, 0, -1});
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 7.0, 1e-12);
  // Slanted onto the cap: from (5, 0, 5) towards (5.5, 0, 3) hits the cap at distance |(0.5, 0,
  // -2)|.
  const Eigen::Vector3d d = Eigen::Vector3d(0.5, 0, -2).normalized();
  const auto t2 = intersect_ray(kC, {5, 0, 5}, d);
  ASSERT_TRUE(t2);
  EXPECT_NEAR(*t2, std::sqrt(0.25 + 4.0), 1e-12);
}

TEST(RayCylinder, MissesAboveAndBeside) {
  EXPECT_FALSE(intersect_ray(kC, {0, 0, 3.5}, {1, 0, 0}));   // over the top
  EXPECT_FALSE(intersect_ray(kC, {0, 1.01, 1}, {1, 0, 0}));  // beside
  EXPECT_FALSE(intersect_ray(kC, {0, 0, 1}, {-1, 0, 0}));    // pointing away
  EXPECT_FALSE(intersect_ray(kC, {5, 0, 4}, {0, 0, 1}));     // above, going up
}

TEST(RayCylinder, InsideHitsAtZero) {
  const auto t = intersect_ray(kC, {5.5, 0.1, 1}, {0, 1, 0});
  ASSERT_TRUE(t);
  EXPECT_EQ(*t, 0.0);
}

TEST(RayCylinder, DistanceClosedForms) {
  EXPECT_NEAR(distance_to(kC, {0, 0, 1}), 4.0, 1e-12);                   // side
  EXPECT_NEAR(distance_to(kC, {5.2, 0, 5}), 2.0, 1e-12);                 // above cap
  EXPECT_NEAR(distance_to(kC, {9, 0, 6}), std::hypot(3.0, 3.0), 1e-12);  // rim corner
  EXPECT_EQ(distance_to(kC, {5, 0.5, 1}), 0.0);                          // inside
}

// Membership oracle: for random rays, every point before the reported hit is outside the
// solid, the hit point is on its boundary, and a ray reported as missing never enters it.
TEST(RayCylinder, RandomRaysAgreeWithMembership) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  int hits = 0;
  for (int n = 0; n < 2000; ++n) {
    const Eigen::Vector3d o(5 + 4 * u(rng), 4 * u(rng), 1.5 + 3 * u(rng));
    Eigen::Vector3d d(u(rng), u(rng), u(rng));
    // Half of the rays aim at a random point near the cylinder so that hits are common.
    if (n % 2 == 0) d = Eigen::Vector3d(5 + 1.2 * u(rng), 1.2 * u(rng), 1.5 + 2 * u(rng)) - o;
    if (d.norm() < 1e-3) continue;
    d.normalize();
    const auto t = intersect_ray(kC, o, d);
    const double range = t ? *t : 12.0;
    for (int k = 0; k < 200; ++k) {
      const double s = range * k / 200.0;
      if (t && *t == 0.0) break;
      EXPECT_GT(distance_to(kC, o + s * d), 0.0) << "ray " << n << " enters before t=" << range;
    }
    if (t) {
      ++hits;
      EXPECT_LT(distance_to(kC, o + *t * d), 1e-9);
      if (*t > 0) {
        EXPECT_GT(distance_to(kC, o + (*t - 1e-6) * d), 0.0);
      }
    }
  }
  EXPECT_GT(hits, 600);  // the sample actually exercises hits
}

}  // namespace
