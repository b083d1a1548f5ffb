// The corridors of the campaign pictures: a polytope's height slice against a brute-force
// point-in-polytope grid, the polygon simplification, the trace's decimation by distance flown
// (scenario/corridor_trace.hpp), the picture's decimation, the JSON round trip and its size.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <vector>

#include "campaign/campaign_pictures.hpp"
#include "campaign/corridor_slice.hpp"
#include "scenario/corridor_trace.hpp"

namespace {

using loong::campaign::CorridorSlice;
using loong::corridor::Halfspace;
using loong::corridor::Polytope;
using V2 = Eigen::Vector2d;
using V3 = Eigen::Vector3d;

double area(const std::vector<V2>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    a += p[i].x() * p[(i + 1) % p.size()].y() - p[i].y() * p[(i + 1) % p.size()].x();
  return 0.5 * a;
}

// Signed distance of q inside a counter-clockwise convex polygon (positive inside).
double inside_margin(const std::vector<V2>& p, const V2& q) {
  double m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const V2 e = p[(i + 1) % p.size()] - p[i];
    const V2 d = q - p[i];
    m = std::min(m, (e.x() * d.y() - e.y() * d.x()) / e.norm());
  }
  return m;
}

bool convex_ccw(const std::vector<V2>& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const V2 a = p[i], b = p[(i + 1) % p.size()], c = p[(i + 2) % p.size()];
    if ((b - a).x() * (c - b).y() - (b - a).y() * (c - b).x() < -1e-9) return false;
  }
  return true;
}

// A random corridor around c: a box (with floor and ceiling) and tilted faces at 1-4 m.
Polytope random_polytope(std::mt19937& rng, const V3& c, int faces) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), d(1.0, 4.0);
  Polytope p;
  loong::corridor::add_box_faces(c - V3(6, 6, 1.5), c + V3(6, 6, 2.0), p);
  for (int i = 0; i < faces; ++i) {
    V3 a(u(rng), u(rng), 0.6 * u(rng));
    a.normalize();
    p.add({a, a.dot(c) + d(rng)});
  }
  return p;
}

TEST(CorridorSlice, HeightSliceMatchesABruteForcePointInPolytopeGrid) {
  std::mt19937 rng(7);
  int compared = 0, slices = 0;
  for (int k = 0; k < 24; ++k) {
    const V3 c(10.0 * k, -3.0, 1.5);
    const Polytope p = random_polytope(rng, c, 4 + k % 28);
    for (double dz : {-1.2, -0.4, 0.0, 0.7, 1.6}) {
      const double z = c.z() + dz;
      const V2 lo = c.head<2>() - V2(8, 8), hi = c.head<2>() + V2(8, 8);
      const std::vector<V2> s = loong::campaign::slice_polytope(p, z, lo, hi);
      // Grid of 0.1 m over the box: every point more than 2 mm inside the polytope is inside the
      // slice, every point more than 2 mm outside is outside; the area matches the count.
      int in_poly = 0;
      for (double x = lo.x() + 0.05; x < hi.x(); x += 0.1)
        for (double y = lo.y() + 0.05; y < hi.y(); y += 0.1) {
          const double e = p.max_excess(V3(x, y, z));
          in_poly += e <= 0.0 ? 1 : 0;
          if (std::abs(e) < 2e-3) continue;  // vertices closer than 1 mm are merged
          ++compared;
          const bool in_slice = !s.empty() && inside_margin(s, V2(x, y)) >= 0.0;
          ASSERT_EQ(in_slice, e < 0.0)
              << "polytope " << k << " z " << z << " at " << x << ", " << y << " excess " << e;
        }
      if (s.empty()) {
        EXPECT_LT(in_poly, 3) << "polytope " << k << " z " << z;
        continue;
      }
      ++slices;
      EXPECT_TRUE(convex_ccw(s));
      EXPECT_LE(s.size(), std::size_t(p.size()) + 4);
      EXPECT_NEAR(area(s), 0.01 * in_poly, 0.02 * area(s) + 0.3) << "polytope " << k;
    }
  }
  EXPECT_GE(slices, 110);  // most heights cut the corridors (the floor is 1.5 m below c)
  EXPECT_GT(compared, 3'000'000);
}

TEST(CorridorSlice, FloorAndCeilingGiveAllOrNothing) {
  Polytope p;
  loong::corridor::add_box_faces(V3(0, 0, 1), V3(2, 3, 2), p);
  const auto s = loong::campaign::slice_polytope(p, 1.5, V2(-10, -10), V2(10, 10));
  ASSERT_EQ(s.size(), 4u);
  EXPECT_NEAR(area(s), 6.0, 1e-12);
  EXPECT_TRUE(loong::campaign::slice_polytope(p, 2.01, V2(-10, -10), V2(10, 10)).empty());
  EXPECT_TRUE(loong::campaign::slice_polytope(p, 0.99, V2(-10, -10), V2(10, 10)).empty());
  // An unbounded slab is cut to the box.
  Polytope slab;
  slab.add({V3(0, 0, 1), 3.0});
  EXPECT_NEAR(area(loong::campaign::slice_polytope(slab, 0.0, V2(-1, -2), V2(1, 2))), 8.0, 1e-12);
}

TEST(CorridorSlice, SimplifiedPolygonIsConvexInsideAndLosesLittleArea) {
  std::vector<V2> circle;
  for (int i = 0; i < 40; ++i)
    circle.emplace_back(5.0 * std::cos(2 * M_PI * i / 40), 5.0 * std::sin(2 * M_PI * i / 40));
  const auto s = loong::campaign::simplify_polygon(circle, 24);
  ASSERT_EQ(s.size(), 24u);
  EXPECT_TRUE(convex_ccw(s));
  for (const V2& q : s) EXPECT_NEAR(q.norm(), 5.0, 1e-12);  // a subset of the vertices
  EXPECT_LT(area(s), area(circle));
  EXPECT_GT(area(s), 0.98 * area(circle));  // 24-gon / 40-gon of a 5 m circle: 98.8 %
  EXPECT_EQ(loong::campaign::simplify_polygon(circle, 50).size(), 40u);
}

// A corridor that differs from cycle to cycle.
Polytope moving_box(double y) {
  Polytope p;
  loong::corridor::add_box_faces(V3(-2, y - 3, 0), V3(2, y + 3, 3), p);
  return p;
}

TEST(CorridorTrace, OnePerSpacingFlownAndBoundedByDoubling) {
  // 100 Hz at 10 m/s: 0.1 m per cycle, 300 m flown.
  loong::scenario::CorridorTrace trace(2.0, 64);
  for (int k = 1; k <= 3000; ++k) {
    const double s = 0.1 * k;
    trace.offer(0.01 * k, s, V3(0, s, 1.5), moving_box(s));
  }
  const auto& items = trace.items();
  // 300 m at 2 m would be 150: the spacing doubled once (to 4 m: 75 > 64) and twice (8 m).
  EXPECT_EQ(trace.spacing(), 8.0);
  EXPECT_LE(items.size(), 64u);
  EXPECT_NEAR(items.front().flown, 0.1, 1e-12);  // the first corridor is kept
  for (std::size_t i = 1; i < items.size(); ++i) {
    const double gap = items[i].flown - items[i - 1].flown;
    EXPECT_GE(gap, 8.0 - 1e-9) << i;
    EXPECT_LE(gap, 8.0 + 0.1 + 1e-9) << i;  // evenly spread: never a gap of two spacings
  }
  EXPECT_GT(items.back().flown, 300.0 - 8.1);  // reaches the end of the flight
  EXPECT_EQ(items.size(), 38u);                // 0.1, 8.1, ..., 296.1
  // The end of the flight: the last corridor offered is added (one more than the capacity at
  // most), once.
  trace.close();
  ASSERT_EQ(trace.items().size(), 39u);
  EXPECT_NEAR(trace.items().back().flown, 300.0, 1e-9);
  trace.close();
  EXPECT_EQ(trace.items().size(), 39u);
}

TEST(CorridorTrace, SameCorridorIsKeptOnceAndEmptyOrOffKeepsNone) {
  loong::scenario::CorridorTrace trace(1.0, 8);
  const Polytope same = moving_box(0.0);
  for (int k = 0; k < 100; ++k) trace.offer(0.01 * k, 0.5 * k, V3(0, 0.5 * k, 1), same);
  EXPECT_EQ(trace.items().size(), 1u);
  trace.close();  // the last one offered is the same corridor: not added
  EXPECT_EQ(trace.items().size(), 1u);
  EXPECT_FALSE(trace.offer(2.0, 60.0, V3::Zero(), Polytope{}));
  loong::scenario::CorridorTrace off(0.0, 8);
  EXPECT_FALSE(off.offer(0.0, 0.0, V3::Zero(), same));
  EXPECT_TRUE(off.items().empty());
}

TEST(CorridorSlice, PictureDecimationKeepsOnePerSpacing) {
  std::vector<CorridorSlice> s;
  for (double f : {0.0, 2.0, 4.1, 6.0, 8.2, 10.0, 12.0, 14.5, 30.0}) s.push_back({0.0, f, 1.5, {}});
  EXPECT_EQ(loong::campaign::decimate_by_distance(s, 5.0),
            (std::vector<std::size_t>{0, 3, 6, 8}));  // 0, 6, 12, 30
  EXPECT_EQ(loong::campaign::decimate_by_distance(s, 0.0).size(), s.size());
  EXPECT_TRUE(loong::campaign::decimate_by_distance({}, 5.0).empty());
  // The row's spacing: at most about 120 corridors over all trials, whole metres.
  std::vector<loong::campaign::TrialTrack> tracks(10);
  for (auto& t : tracks) {
    t.corridor_spacing = 2.0;
    t.corridors = {{0.0, 0.0, 1.5, {}}, {0.0, 101.0, 1.5, {}}};
  }
  EXPECT_EQ(loong::campaign::drawn_corridor_spacing(tracks), 9.0);  // ceil(1010 / 120)
  tracks.resize(1);
  EXPECT_EQ(loong::campaign::drawn_corridor_spacing(tracks), 2.0);  // the trace's own
}

TEST(CorridorSlice, JsonRoundTripIsExactAndBoundedInSize) {
  // The worst case a trial can write: a full trace (64) of corridors with the MPCC's face
  // budget (32 faces, ciri.hpp) whose slices have more vertices than kept.
  std::mt19937 rng(3);
  loong::scenario::CorridorTrace trace(2.0, 64);
  for (int k = 0; k < 2000; ++k) {
    const V3 c(0.0, 0.5 * k, 1.5);
    Polytope p;
    for (int i = 0; i < 32; ++i) {  // a 32-gon prism around c, slightly tilted faces
      const double a = 2 * M_PI * (i + 0.01 * (k % 7)) / 32;
      const V3 n = V3(std::cos(a), std::sin(a), 0.05 * std::sin(3 * a)).normalized();
      p.add({n, n.dot(c) + 3.0 + 0.001 * k});
    }
    trace.offer(0.01 * k, 0.5 * k, c, p);
  }
  ASSERT_EQ(trace.items().size(), 63u);  // doubled to 16 m: 0, 16, ..., 992 (63 of 64)
  const auto slices = loong::campaign::trace_slices(trace.items());
  ASSERT_EQ(slices.size(), trace.items().size());
  for (const CorridorSlice& s : slices) {
    EXPECT_EQ(s.polygon.size(), loong::campaign::kMaxSliceVertices);
    EXPECT_TRUE(convex_ccw(s.polygon));
  }
  const nlohmann::json j = loong::campaign::slices_json(slices, trace.spacing());
  const std::string text = j.dump(2);                      // as `loong sim --json` writes it
  EXPECT_LT(text.size(), 55'000u) << text.size();          // 51.0 kB
  EXPECT_LT(j.dump().size(), 22'000u) << j.dump().size();  // 20.7 kB
  const auto back = loong::campaign::read_slices(nlohmann::json::parse(text));
  ASSERT_EQ(back.size(), slices.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].time, slices[i].time);
    EXPECT_EQ(back[i].flown, slices[i].flown);
    EXPECT_EQ(back[i].z, slices[i].z);
    EXPECT_EQ(back[i].polygon, slices[i].polygon);
  }
  EXPECT_EQ(nlohmann::json::parse(text)["spacing"].get<double>(), 16.0);
  // A malformed slice is refused.
  nlohmann::json bad = j;
  bad["slices"][0]["xy"] = {1.0, 2.0, 3.0};
  EXPECT_THROW(loong::campaign::read_slices(bad), std::invalid_argument);
  bad["slices"][0].erase("z");
  EXPECT_THROW(loong::campaign::read_slices(bad), nlohmann::json::exception);
}

}  // namespace
