#include "loong/mapping/sliding_voxel_map.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>
#include <vector>

#include "mapping_test_oracles.hpp"

namespace loong::mapping {
namespace {

struct VoxelLess {
  bool operator()(const Voxel& a, const Voxel& b) const {
    if (a.x() != b.x()) return a.x() < b.x();
    if (a.y() != b.y()) return a.y() < b.y();
    return a.z() < b.z();
  }
};
// Expected contents: occupied voxel -> latest point inserted into it.
using Expected = std::map<Voxel, Eigen::Vector3d, VoxelLess>;

Voxel floorVoxel(const Eigen::Vector3d& p, double res) {
  return Voxel(static_cast<int>(std::floor(p.x() / res)), static_cast<int>(std::floor(p.y() / res)),
               static_cast<int>(std::floor(p.z() / res)));
}

// Checks occupancy, stored points and the inflation counter of every window voxel against a
// brute-force recomputation from the expected occupied set.
void expectMatchesBruteForce(const SlidingVoxelMap& map, const Expected& expected, double radius) {
  const double res = map.resolution();
  std::size_t mismatches = 0;
  EXPECT_EQ(map.occupiedCount(), expected.size());
  Voxel v;
  const Voxel lo = map.windowOrigin(), hi = map.windowMax();
  for (v.z() = lo.z(); v.z() <= hi.z(); ++v.z()) {
    for (v.y() = lo.y(); v.y() <= hi.y(); ++v.y()) {
      for (v.x() = lo.x(); v.x() <= hi.x(); ++v.x()) {
        const auto it = expected.find(v);
        const bool occ = it != expected.end();
        if (map.occupied(v) != occ) ++mismatches;
        if (occ) {
          const double err = (map.storedPoint(v) - it->second).cwiseAbs().maxCoeff();
          if (err > res / 512.0 + 1e-15) ++mismatches;
        }
        int count = 0;
        const Eigen::Vector3d c = map.voxelCentre(v);
        for (const auto& [o, p] : expected) {
          if ((map.voxelCentre(o) - c).norm() <= radius + 1e-9) ++count;
        }
        if (map.inflationCount(v) != count) ++mismatches;
        if (map.inflated(v) != (count > 0)) ++mismatches;
      }
    }
  }
  EXPECT_EQ(mismatches, 0u);
}

LocalMapConfig smallConfig(double radius) {
  LocalMapConfig cfg;
  cfg.resolution = 0.1;
  cfg.window_size = Eigen::Vector3d(2.4, 2.0, 0.8);
  cfg.inflation_radius = radius;
  // The oracles below model the latest point of a voxel; keep_first_point has its own tests.
  cfg.keep_first_point = false;
  return cfg;
}

TEST(SlidingVoxelMap, DimensionsAndWindowFollowConfig) {
  SlidingVoxelMap map(smallConfig(0.2), Eigen::Vector3d(1.05, -0.35, 0.0));
  EXPECT_EQ(map.dims(), Eigen::Vector3i(24, 20, 8));
  // Centre voxel (10, -4, 0) minus half the dims.
  EXPECT_EQ(map.windowOrigin(), Voxel(10 - 12, -4 - 10, 0 - 4));
  EXPECT_EQ(map.occupiedCount(), 0u);
  // Empty map: nothing occupied or inflated anywhere, queries return nothing.
  EXPECT_FALSE(map.inflatedAt(Eigen::Vector3d(1.0, -0.3, 0.0)));
  std::vector<Eigen::Vector3d> out;
  EXPECT_EQ(map.queryBox(Eigen::Vector3d::Constant(-10), Eigen::Vector3d::Constant(10), out), 0u);
}

TEST(SlidingVoxelMap, InflationSphereMatchesAnalyticCount) {
  // Number of integer points with x^2+y^2+z^2 <= 4 is 33; <= 1 is 7; radius 0 only the voxel.
  EXPECT_EQ(SlidingVoxelMap(smallConfig(0.2)).inflationOffsets().size(), 33u);
  EXPECT_EQ(SlidingVoxelMap(smallConfig(0.1)).inflationOffsets().size(), 7u);
  EXPECT_EQ(SlidingVoxelMap(smallConfig(0.0)).inflationOffsets().size(), 1u);
  EXPECT_EQ(SlidingVoxelMap(smallConfig(0.15)).inflationOffsets().size(), 19u);  // <= 2.25
}

TEST(SlidingVoxelMap, InflationMatchesBruteForceDistance) {
  std::mt19937 rng(7);
  for (double radius : {0.0, 0.1, 0.17, 0.25, 0.3}) {
    SlidingVoxelMap map(smallConfig(radius), Eigen::Vector3d(0.3, 0.2, 1.0));
    const auto pts = testing::randomPointsInWindow(map, 120, rng);
    const InsertStats st = map.insert(pts);
    Expected expected;
    for (const auto& p : pts) expected[floorVoxel(p, 0.1)] = p;
    EXPECT_EQ(st.inserted, pts.size());
    EXPECT_EQ(st.new_voxels, expected.size());
    expectMatchesBruteForce(map, expected, radius);
  }
}

TEST(SlidingVoxelMap, SlidingKeepsVoxelsThatStayAndForgetsOnesThatLeave) {
  std::mt19937 rng(11);
  const double radius = 0.2;
  SlidingVoxelMap map(smallConfig(radius));
  Expected expected;
  std::uniform_real_distribution<double> step(-0.45, 0.45);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int round = 0; round < 12; ++round) {
    const auto pts = testing::randomPointsInWindow(map, 60, rng);
    map.insert(pts);
    for (const auto& p : pts) expected[floorVoxel(p, 0.1)] = p;
    // Mostly small moves (partial slabs), one jump larger than the window (everything leaves).
    if (round == 6) {
      centre += Eigen::Vector3d(5.0, 0.0, 0.0);
    } else {
      centre += Eigen::Vector3d(step(rng), step(rng), 0.5 * step(rng));
    }
    map.recenter(centre);
    for (auto it = expected.begin(); it != expected.end();) {
      it = map.inWindow(it->first) ? std::next(it) : expected.erase(it);
    }
    expectMatchesBruteForce(map, expected, radius);
  }
}

TEST(SlidingVoxelMap, VoxelThatLeftStaysForgottenWhenWindowReturns) {
  SlidingVoxelMap map(smallConfig(0.2));
  const Eigen::Vector3d p(0.95, 0.05, 0.05);  // near the +x face of the window
  map.insert(std::span<const Eigen::Vector3d>(&p, 1));
  ASSERT_TRUE(map.occupiedAt(p));
  map.recenter(Eigen::Vector3d(-0.5, 0.0, 0.0));  // p leaves
  EXPECT_FALSE(map.occupiedAt(p));
  map.recenter(Eigen::Vector3d(0.0, 0.0, 0.0));  // p's voxel is back in the window, but empty
  EXPECT_FALSE(map.occupiedAt(p));
  EXPECT_FALSE(map.inflatedAt(p));
  EXPECT_EQ(map.occupiedCount(), 0u);
}

TEST(SlidingVoxelMap, NonFiniteAndOutsidePointsAreCountedAndDropped) {
  SlidingVoxelMap map(smallConfig(0.2));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<Eigen::Vector3d> pts = {{0.05, 0.05, 0.05}, {nan, 0.0, 0.0}, {0.0, inf, 0.0},
                                            {0.0, 0.0, -inf},   {5.0, 0.0, 0.0}, {1e300, 0.0, 0.0},
                                            {0.07, 0.02, 0.01},  // same voxel as the first
                                            {-0.55, 0.3, 0.2}};
  const InsertStats st = map.insert(pts);
  EXPECT_EQ(st.non_finite, 3u);
  EXPECT_EQ(st.outside_window, 2u);
  EXPECT_EQ(st.inserted, 3u);
  EXPECT_EQ(st.new_voxels, 2u);
  EXPECT_EQ(map.occupiedCount(), 2u);
  EXPECT_EQ(map.totals().non_finite, 3u);
  map.insert(pts);
  EXPECT_EQ(map.totals().non_finite, 6u);
  EXPECT_EQ(map.totals().outside_window, 4u);
  EXPECT_EQ(map.occupiedCount(), 2u);
  // The latest point of a voxel is kept.
  EXPECT_LE((map.storedPoint(Voxel(0, 0, 0)) - pts[6]).cwiseAbs().maxCoeff(), 0.1 / 512.0);
}

// insert() rejects most outside points by a comparison in metres before dividing: points on and
// near every face of the window (exact voxel boundaries, one ulp either side, a voxel out) and
// far outside are counted and stored exactly as floor(p / res) says.
TEST(SlidingVoxelMap, PointsAtTheWindowFacesAreInsideExactlyWhenTheirVoxelIs) {
  SlidingVoxelMap map(smallConfig(0.2));
  map.recenter(Eigen::Vector3d(0.33, -0.71, 0.45));
  const double res = map.resolution();
  const Voxel lo = map.windowOrigin(), hi = map.windowMax();
  std::vector<Eigen::Vector3d> pts;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int a = 0; a < 3; ++a)
    for (const int face : {lo[a], hi[a] + 1})
      for (const int dv : {-2, -1, 0, 1})
        for (const double nudge : {-1.0, 0.0, 1.0})
          for (int k = 0; k < 4; ++k) {
            Eigen::Vector3d p;
            for (int b = 0; b < 3; ++b) p[b] = (lo[b] + u(rng) * (hi[b] + 1 - lo[b])) * res;
            const double x = (face + dv) * res;
            p[a] = nudge == 0.0 ? x : std::nextafter(x, nudge * 1e300);
            pts.push_back(p);
          }
  pts.push_back(Eigen::Vector3d(0.0, 0.0, 1e6));
  std::size_t inside = 0;
  for (const Eigen::Vector3d& p : pts) {
    const Eigen::Vector3d f = (p / res).array().floor();
    inside += (f.array() >= lo.cast<double>().array()).all() &&
              (f.array() <= hi.cast<double>().array()).all();
  }
  const InsertStats st = map.insert(pts);
  EXPECT_EQ(st.inserted, inside);
  EXPECT_EQ(st.outside_window, pts.size() - inside);
  EXPECT_GT(inside, 50u);
  EXPECT_GT(pts.size() - inside, 50u);
  for (const Eigen::Vector3d& p : pts) {
    const Eigen::Vector3d f = (p / res).array().floor();
    const bool in = (f.array() >= lo.cast<double>().array()).all() &&
                    (f.array() <= hi.cast<double>().array()).all();
    EXPECT_EQ(map.occupiedAt(p), in) << p.transpose();
  }
}

// queryBox scans the occupancy bitset row by row across the ring buffer's wrap: after the window
// slid (voxels left, storage reused), it must return exactly the occupied voxels' points in the
// box, found here by visiting every voxel of the window.
TEST(SlidingVoxelMap, BoxQueryMatchesVoxelScanAfterSliding) {
  std::mt19937 rng(11);
  SlidingVoxelMap map(smallConfig(0.2));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> out;
  for (int step = 0; step < 12; ++step) {
    map.recenter(Eigen::Vector3d(0.37 * step, -0.23 * step, 0.11 * step));
    map.insert(testing::randomPointsInWindow(map, 300, rng));
    const Eigen::Vector3d span = map.windowMaxCorner() - map.windowMinCorner();
    for (int trial = 0; trial < 10; ++trial) {
      Eigen::Vector3d a, b;
      for (int k = 0; k < 3; ++k) {
        // Boxes partly outside the window too (clipped by the query).
        a[k] = map.windowMinCorner()[k] + span[k] * (0.5 + 0.6 * u(rng));
        b[k] = map.windowMinCorner()[k] + span[k] * (0.5 + 0.6 * u(rng));
      }
      const Eigen::Vector3d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
      map.queryBox(lo, hi, out);
      std::size_t want = 0;
      const Voxel o = map.windowOrigin(), e = map.windowMax();
      for (int z = o.z(); z <= e.z(); ++z)
        for (int y = o.y(); y <= e.y(); ++y)
          for (int x = o.x(); x <= e.x(); ++x) {
            if (!map.occupied(Voxel(x, y, z))) continue;
            const Eigen::Vector3d q = map.storedPoint(Voxel(x, y, z));
            if ((q.array() >= lo.array()).all() && (q.array() <= hi.array()).all()) ++want;
          }
      ASSERT_EQ(out.size(), want) << "step " << step << " trial " << trial;
      for (const auto& q : out) {
        ASSERT_TRUE((q.array() >= lo.array()).all() && (q.array() <= hi.array()).all());
        ASSERT_TRUE(map.occupiedAt(q));
      }
    }
  }
}

TEST(SlidingVoxelMap, BoxQueryReturnsExactlyThePointsInTheBox) {
  std::mt19937 rng(3);
  SlidingVoxelMap map(smallConfig(0.2));
  const auto pts = testing::randomPointsInWindow(map, 400, rng);
  map.insert(pts);
  Expected expected;
  for (const auto& p : pts) expected[floorVoxel(p, 0.1)] = p;
  std::vector<Eigen::Vector3d> out;
  out.reserve(expected.size());
  std::uniform_real_distribution<double> u(-1.6, 1.6);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Vector3d a(u(rng), u(rng), 0.5 * u(rng)), b(u(rng), u(rng), 0.5 * u(rng));
    const Eigen::Vector3d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
    const std::size_t n = map.queryBox(lo, hi, out);
    ASSERT_EQ(n, out.size());
    // Brute force over the stored points (the map's point is the quantised latest point).
    std::size_t want = 0;
    for (const auto& [v, p] : expected) {
      const Eigen::Vector3d q = map.storedPoint(v);
      if ((q.array() >= lo.array()).all() && (q.array() <= hi.array()).all()) ++want;
    }
    EXPECT_EQ(n, want);
    for (const auto& q : out) {
      EXPECT_TRUE((q.array() >= lo.array()).all() && (q.array() <= hi.array()).all());
      EXPECT_TRUE(map.occupiedAt(q));
    }
  }
  EXPECT_THROW(map.queryBox(Eigen::Vector3d::Constant(std::nan("")), Eigen::Vector3d::Ones(), out),
               std::invalid_argument);
}

// changedSince is what lets the front end skip re-certifying a corridor: whenever it says "no
// change" for a box, the box query must return exactly what it returned at the stamp. Also: the
// same points inserted again change nothing, and new points do get reported.
TEST(SlidingVoxelMap, ChangedSinceIsFalseOnlyWhenTheBoxQueryIsUnchanged) {
  std::mt19937 rng(11);
  SlidingVoxelMap map(smallConfig(0.2));
  std::uniform_real_distribution<double> u(-1.6, 1.6), shift(-0.35, 0.35), size(0.05, 0.8);
  const auto sorted_query = [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    std::vector<Eigen::Vector3d> out;
    out.reserve(5000);
    map.queryBox(lo, hi, out);
    std::sort(out.begin(), out.end(), [](const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
      return std::lexicographical_compare(x.data(), x.data() + 3, y.data(), y.data() + 3);
    });
    return out;
  };
  int reported = 0, unchanged = 0, changed = 0;
  for (int round = 0; round < 60; ++round) {
    if (round % 5 == 4) map.recenter(Eigen::Vector3d(shift(rng), shift(rng), 0.2 * shift(rng)));
    const auto pts = testing::randomPointsInWindow(map, 40, rng);
    map.insert(pts);
    const std::uint32_t stamp = map.changeStamp();
    std::vector<Eigen::AlignedBox3d> boxes;
    std::vector<std::vector<Eigen::Vector3d>> before;
    for (int k = 0; k < 20; ++k) {
      const Eigen::Vector3d c(u(rng), u(rng), 0.25 * u(rng));
      const Eigen::Vector3d h(size(rng), size(rng), 0.5 * size(rng));
      boxes.emplace_back(c - h, c + h);
      before.push_back(sorted_query(c - h, c + h));
    }
    map.insert(pts);  // the same points again: nothing moves
    EXPECT_FALSE(map.changedSince(map.windowMinCorner(), map.windowMaxCorner(), stamp));
    map.insert(testing::randomPointsInWindow(map, 2, rng));
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      const bool differs = sorted_query(boxes[k].min(), boxes[k].max()) != before[k];
      const bool says = map.changedSince(boxes[k].min(), boxes[k].max(), stamp);
      if (!says) {
        EXPECT_FALSE(differs) << "round " << round << " box " << k;
      }
      reported += says ? 1 : 0;
      unchanged += says ? 0 : 1;
      changed += differs ? 1 : 0;
    }
  }
  EXPECT_GT(changed, 10);     // the check above was exercised
  EXPECT_GT(unchanged, 100);  // and the answer is not simply "always changed"
  EXPECT_GE(reported, changed);
  EXPECT_THROW(
      map.changedSince(Eigen::Vector3d::Constant(std::nan("")), Eigen::Vector3d::Ones(), 0),
      std::invalid_argument);
}

// queryChangedSince(box, S) must return every point of the box that is new or moved since stamp
// S (what a certificate made at S has not seen) and nothing outside the box; it is a subset of
// queryBox and, when only a few blocks changed, a much smaller one.
TEST(SlidingVoxelMap, QueryChangedSinceHoldsEveryNewOrMovedPointOfTheBox) {
  std::mt19937 rng(23);
  SlidingVoxelMap map(smallConfig(0.2));
  std::uniform_real_distribution<double> u(-1.6, 1.6), shift(-0.35, 0.35), size(0.05, 0.8);
  using Points = std::vector<Eigen::Vector3d>;
  const auto less = [](const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
    return std::lexicographical_compare(x.data(), x.data() + 3, y.data(), y.data() + 3);
  };
  const auto sorted = [&](Points p) {
    std::sort(p.begin(), p.end(), less);
    return p;
  };
  Points out;
  out.reserve(5000);
  map.insert(testing::randomPointsInWindow(map, 200, rng));
  map.queryBox(map.windowMinCorner(), map.windowMaxCorner(), out);
  const Points everything = sorted(out);
  map.queryChangedSince(map.windowMinCorner(), map.windowMaxCorner(), 0, out);
  EXPECT_EQ(sorted(out), everything);  // from the start, every point is new
  std::size_t total_changed = 0, total_box = 0, new_points = 0;
  for (int round = 0; round < 60; ++round) {
    if (round % 5 == 4) map.recenter(Eigen::Vector3d(shift(rng), shift(rng), 0.2 * shift(rng)));
    map.insert(testing::randomPointsInWindow(map, 40, rng));
    const std::uint32_t stamp = map.changeStamp();
    std::vector<Eigen::AlignedBox3d> boxes;
    std::vector<Points> before;
    for (int k = 0; k < 20; ++k) {
      const Eigen::Vector3d c(u(rng), u(rng), 0.25 * u(rng));
      const Eigen::Vector3d h(size(rng), size(rng), 0.5 * size(rng));
      boxes.emplace_back(c - h, c + h);
      map.queryBox(c - h, c + h, out);
      before.push_back(sorted(out));
    }
    // New points, and moved ones (a second point in an occupied voxel replaces the first).
    if (round % 3 == 2) map.recenter(Eigen::Vector3d(shift(rng), shift(rng), 0.2 * shift(rng)));
    map.insert(testing::randomPointsInWindow(map, 3, rng));
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      map.queryBox(boxes[k].min(), boxes[k].max(), out);
      const Points now = sorted(out);
      map.queryChangedSince(boxes[k].min(), boxes[k].max(), stamp, out);
      const Points changed = sorted(out);
      EXPECT_TRUE(std::includes(now.begin(), now.end(), changed.begin(), changed.end(), less))
          << "round " << round << " box " << k;
      Points fresh;
      std::set_difference(now.begin(), now.end(), before[k].begin(), before[k].end(),
                          std::back_inserter(fresh), less);
      EXPECT_TRUE(std::includes(changed.begin(), changed.end(), fresh.begin(), fresh.end(), less))
          << "round " << round << " box " << k;
      total_changed += changed.size();
      total_box += now.size();
      new_points += fresh.size();
    }
  }
  EXPECT_GT(new_points, 20u);               // the inclusion above was exercised
  EXPECT_LT(2 * total_changed, total_box);  // and the query does filter
  EXPECT_THROW(map.queryChangedSince(Eigen::Vector3d::Constant(std::nan("")),
                                     Eigen::Vector3d::Ones(), 0, out),
               std::invalid_argument);
}

// blockedNeighbours against inflated() / inWindow() / the box, voxel by voxel, on a map that
// slid (ring wrap inside the neighbourhoods) and with boxes cutting through the neighbourhoods.
TEST(SlidingVoxelMap, BlockedNeighboursMatchesTheVoxelQueries) {
  std::mt19937 rng(31);
  SlidingVoxelMap map(smallConfig(0.2));
  std::uniform_real_distribution<double> shift(-0.35, 0.35);
  int blocked_seen = 0, free_seen = 0;
  for (int round = 0; round < 8; ++round) {
    map.recenter(Eigen::Vector3d(shift(rng), shift(rng), 0.2 * shift(rng)));
    map.insert(testing::randomPointsInWindow(map, 30, rng));
    const Voxel o = map.windowOrigin(), m = map.windowMax();
    std::uniform_int_distribution<int> ux(o.x(), m.x()), uy(o.y(), m.y()), uz(o.z(), m.z());
    for (int k = 0; k < 300; ++k) {
      const Voxel v(ux(rng), uy(rng), uz(rng));
      // Boxes from the whole window (and beyond) down to ones ending right next to v.
      Voxel lo(ux(rng), uy(rng), uz(rng)), hi(ux(rng), uy(rng), uz(rng));
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
      if (k % 3 == 0) lo = o - Voxel::Ones(), hi = m + Voxel::Ones();
      const std::uint32_t mask = map.blockedNeighbours(v, lo, hi);
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const Voxel u = v + Voxel(dx, dy, dz);
            const bool in_box = (u.array() >= lo.array()).all() && (u.array() <= hi.array()).all();
            const bool expected = !map.inWindow(u) || !in_box || map.inflated(u);
            const int bit = (dx + 1) + 3 * (dy + 1) + 9 * (dz + 1);
            ASSERT_EQ(((mask >> bit) & 1u) != 0, expected)
                << "round " << round << " voxel " << v.transpose() << " offset " << dx << dy << dz;
            (expected ? blocked_seen : free_seen) += 1;
          }
      EXPECT_EQ(mask >> 27, 0u);
    }
  }
  EXPECT_GT(blocked_seen, 1000);
  EXPECT_GT(free_seen, 1000);
}

TEST(SlidingVoxelMap, BadConfigAndCentreThrowWithMessage) {
  LocalMapConfig cfg = smallConfig(0.2);
  cfg.resolution = 0.0;
  EXPECT_THROW(SlidingVoxelMap{cfg}, std::invalid_argument);
  cfg = smallConfig(0.2);
  cfg.window_size.x() = std::nan("");
  EXPECT_THROW(SlidingVoxelMap{cfg}, std::invalid_argument);
  cfg = smallConfig(-0.1);
  EXPECT_THROW(SlidingVoxelMap{cfg}, std::invalid_argument);
  cfg = smallConfig(0.2);
  cfg.window_size = Eigen::Vector3d(1e4, 1e4, 1e4);
  try {
    SlidingVoxelMap m(cfg);
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("window_size"), std::string::npos);
  }
  SlidingVoxelMap map(smallConfig(0.2));
  EXPECT_THROW(map.recenter(Eigen::Vector3d(std::nan(""), 0, 0)), std::invalid_argument);
  EXPECT_THROW(map.recenter(Eigen::Vector3d(1e300, 0, 0)), std::invalid_argument);
}

// keep_first_point: the first return of a voxel stays its point, so a later return in the same
// voxel neither moves it nor marks its block changed (the corridor certificates stay valid).
TEST(SlidingVoxelMap, KeepFirstPointKeepsThePointAndChangesNothing) {
  LocalMapConfig cfg = smallConfig(0.2);
  cfg.keep_first_point = true;
  SlidingVoxelMap map(cfg);
  const std::vector<Eigen::Vector3d> first = {{0.05, 0.05, 0.05}, {-0.55, 0.35, 0.25}};
  map.insert(first);
  const std::uint32_t stamp = map.changeStamp();
  const std::vector<Eigen::Vector3d> later = {{0.07, 0.02, 0.01}, {-0.51, 0.38, 0.22}};
  const InsertStats st = map.insert(later);
  EXPECT_EQ(st.inserted, 2u);
  EXPECT_EQ(st.new_voxels, 0u);
  EXPECT_LE((map.storedPoint(Voxel(0, 0, 0)) - first[0]).cwiseAbs().maxCoeff(),
            0.1 / 512.0 + 1e-12);
  EXPECT_LE((map.storedPoint(Voxel(-6, 3, 2)) - first[1]).cwiseAbs().maxCoeff(),
            0.1 / 512.0 + 1e-12);
  const Eigen::Vector3d lo = map.windowMinCorner(), hi = map.windowMaxCorner();
  EXPECT_FALSE(map.changedSince(lo, hi, stamp));
  std::vector<Eigen::Vector3d> changed;
  changed.reserve(16);
  EXPECT_EQ(map.queryChangedSince(lo, hi, stamp, changed), 0u);
  // A new voxel still changes its block.
  map.insert(std::vector<Eigen::Vector3d>{{0.35, 0.05, 0.05}});
  EXPECT_TRUE(map.changedSince(lo, hi, stamp));
}

// A random cloud (several points per voxel, points outside the window, non-finite ones) inserted
// at once, and staged then inserted in chunks of every size: the same map, stored points and
// inflation included, for both stored-point rules and a staging capacity below the cloud's size.
TEST(SlidingVoxelMap, StagedChunkedInsertionEqualsOneInsert) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.6, 1.6);
  std::vector<Eigen::Vector3d> cloud;
  for (int i = 0; i < 1500; ++i) cloud.emplace_back(u(rng), u(rng), 0.4 * u(rng));
  for (int i = 0; i < 300; ++i)
    cloud.push_back(cloud[static_cast<std::size_t>(i) * 3] + Eigen::Vector3d(0.01, -0.01, 0.005));
  cloud.emplace_back(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  cloud.emplace_back(0.0, std::numeric_limits<double>::infinity(), 0.0);
  std::shuffle(cloud.begin(), cloud.end(), rng);
  for (const bool keep_first : {true, false}) {
    for (const std::size_t capacity : {std::size_t{4096}, std::size_t{500}}) {
      for (const std::size_t chunk : {std::size_t{1}, std::size_t{7}, std::size_t{400}}) {
        LocalMapConfig cfg = smallConfig(0.2);
        cfg.keep_first_point = keep_first;
        SlidingVoxelMap once(cfg, Eigen::Vector3d(0.1, -0.2, 0.0));
        once.insert(cloud);
        cfg.staging_capacity = capacity;
        SlidingVoxelMap staged(cfg, Eigen::Vector3d(0.1, -0.2, 0.0));
        staged.stage(cloud);
        while (staged.stagedCount() > 0) staged.insertStaged(chunk);
        SCOPED_TRACE(::testing::Message() << "keep_first " << keep_first << " capacity " << capacity
                                          << " chunk " << chunk);
        EXPECT_EQ(staged.occupiedCount(), once.occupiedCount());
        EXPECT_EQ(staged.totals().inserted, once.totals().inserted);
        EXPECT_EQ(staged.totals().new_voxels, once.totals().new_voxels);
        EXPECT_EQ(staged.totals().non_finite, once.totals().non_finite);
        EXPECT_EQ(staged.totals().outside_window, once.totals().outside_window);
        std::size_t mismatches = 0;
        Voxel v;
        const Voxel lo = once.windowOrigin(), hi = once.windowMax();
        for (v.z() = lo.z(); v.z() <= hi.z(); ++v.z())
          for (v.y() = lo.y(); v.y() <= hi.y(); ++v.y())
            for (v.x() = lo.x(); v.x() <= hi.x(); ++v.x())
              mismatches += staged.occupied(v) != once.occupied(v) ||
                            staged.inflated(v) != once.inflated(v) ||
                            staged.storedPoint(v) != once.storedPoint(v);
        EXPECT_EQ(mismatches, 0u);
      }
    }
  }
}

// A new stage() first inserts what is left of the previous one; clear() drops staged points.
TEST(SlidingVoxelMap, StageInsertsThePreviousRestFirstAndClearDropsIt) {
  LocalMapConfig cfg = smallConfig(0.2);
  cfg.staging_capacity = 8;
  SlidingVoxelMap map(cfg);
  const std::vector<Eigen::Vector3d> a = {{0.05, 0.05, 0.05}, {0.35, 0.05, 0.05}};
  const std::vector<Eigen::Vector3d> b = {{-0.55, 0.3, 0.2}};
  map.stage(a);
  EXPECT_EQ(map.stagedCount(), 2u);
  EXPECT_EQ(map.occupiedCount(), 0u);
  map.insertStaged(1);
  EXPECT_EQ(map.occupiedCount(), 1u);
  map.stage(b);
  EXPECT_EQ(map.occupiedCount(), 2u);  // a's rest went in first
  EXPECT_EQ(map.stagedCount(), 1u);
  map.clear();
  EXPECT_EQ(map.stagedCount(), 0u);
  map.insertStaged(10);
  EXPECT_EQ(map.occupiedCount(), 0u);
}

}  // namespace
}  // namespace loong::mapping
