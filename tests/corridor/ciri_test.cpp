// CIRI corridors: a closed-form scene, the safety certificate on thousands of random scenes
// (independent check in corridor_check.hpp), the MPCC face budget, and bad input.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <random>
#include <vector>

#include "corridor/ciri.hpp"
#include "corridor_check.hpp"

namespace loong::corridor {
namespace {

using test::certified;

const Eigen::Vector3d kLo(-3, -3, -3), kHi(3, 3, 3);

TEST(Ciri, SinglePointBesideSeedGivesTangentPlane) {
  // Seed along x, one point at y = 1: by symmetry every round's face is y <= 1 - r, and the
  // final inscribed ellipsoid is the one of the box [-3,3] x [-3,0.8] x [-3,3].
  const std::vector<Eigen::Vector3d> pts = {{0, 1, 0}};
  CorridorOptions opt;
  opt.robot_radius = 0.2;
  opt.mvie = MvieOptions{};  // tight ellipsoid for the closed-form comparison
  CorridorBuilder builder;
  Corridor c;
  ASSERT_EQ(builder.build({-1, 0, 0}, {1, 0, 0}, pts, kLo, kHi, opt, c), CorridorStatus::kOk);
  ASSERT_EQ(c.full.size(), 7);
  EXPECT_NEAR((c.full.faces[6].a - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-9);
  EXPECT_NEAR(c.full.faces[6].b, 0.8, 1e-9);
  const Eigen::Matrix3d Q = c.ellipsoid.L * c.ellipsoid.L.transpose();
  EXPECT_NEAR(Q(0, 0), 9.0, 1e-3);
  EXPECT_NEAR(Q(1, 1), 1.9 * 1.9, 1e-3);
  EXPECT_NEAR(Q(2, 2), 9.0, 1e-3);
  EXPECT_NEAR(c.ellipsoid.d.y(), -1.1, 1e-3);
  EXPECT_TRUE(certified(c.full, {-1, 0, 0}, {1, 0, 0}, pts, 0.2));
  EXPECT_TRUE(certified(c.mpcc, {-1, 0, 0}, {1, 0, 0}, pts, 0.2));
}

TEST(Ciri, PointBeyondSeedEndKeepsSeedInside) {
  // The ellipsoid-tangent plane through this point would cut the seed end; the fallback plane
  // (normal from the nearest seed point) must keep the seed and still clear the ball.
  const std::vector<Eigen::Vector3d> pts = {{1.25, 0.1, 0}, {-1.3, -0.05, 0.05}};
  CorridorOptions opt;
  opt.robot_radius = 0.2;
  CorridorBuilder builder;
  Corridor c;
  ASSERT_EQ(builder.build({-1, 0, 0}, {1, 0, 0}, pts, kLo, kHi, opt, c), CorridorStatus::kOk);
  EXPECT_TRUE(certified(c.full, {-1, 0, 0}, {1, 0, 0}, pts, 0.2));
  EXPECT_TRUE(certified(c.mpcc, {-1, 0, 0}, {1, 0, 0}, pts, 0.2));
}

struct Scene {
  Eigen::Vector3d s0, s1;
  std::vector<Eigen::Vector3d> points;
  double r;
};

// Uniform clutter plus a few point "walls" close to the seed; points within r of the seed are
// dropped so the scene is valid.
Scene random_scene(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0), U01(0.0, 1.0);
  Scene s;
  s.r = 0.3 * U01(rng);
  s.s0 = Eigen::Vector3d(2.5 * U(rng), 2.5 * U(rng), 2.5 * U(rng));
  s.s1 = s.s0 + Eigen::Vector3d(U(rng), U(rng), U(rng)) * 2.0 * U01(rng);
  s.s1 = s.s1.cwiseMax(kLo).cwiseMin(kHi);
  const int n = 5 + static_cast<int>(80 * U01(rng));
  for (int i = 0; i < n; ++i)
    s.points.push_back(Eigen::Vector3d(3.5 * U(rng), 3.5 * U(rng), 3.5 * U(rng)));
  const int walls = static_cast<int>(4 * U01(rng));
  for (int w = 0; w < walls; ++w) {
    const Eigen::Vector3d c = s.s0 + U01(rng) * (s.s1 - s.s0);
    const Eigen::Vector3d n = Eigen::Vector3d(U(rng), U(rng), U(rng)).normalized();
    const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
    const Eigen::Vector3d base = c + n * (s.r + 0.05 + 0.5 * U01(rng));
    for (int i = 0; i < 25; ++i) s.points.push_back(base + 0.6 * U(rng) * t1 + 0.6 * U(rng) * t2);
  }
  std::erase_if(s.points, [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d ab = s.s1 - s.s0;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - s.s0).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (s.s0 + t * ab)).norm() < s.r + 1e-6;
  });
  return s;
}

void run_campaign(int scenes, unsigned seed) {
  std::mt19937 rng(seed);
  CorridorBuilder builder;
  Corridor c;
  int tight_budget_scenes = 0, not_certified = 0, grew = 0;
  for (int k = 0; k < scenes; ++k) {
    const Scene s = random_scene(rng);
    CorridorOptions opt;
    opt.robot_radius = s.r;
    opt.max_faces = (k % 3 == 0) ? 8 : 32;  // every third scene forces face dropping
    const CorridorStatus st = builder.build(s.s0, s.s1, s.points, kLo, kHi, opt, c);
    if (st == CorridorStatus::kNotCertified) {
      ++not_certified;
      EXPECT_EQ(c.mpcc.size(), 0);
    } else {
      ASSERT_TRUE(usable(st)) << "scene " << k << ": " << to_string(st);
      ASSERT_TRUE(certified(c.mpcc, s.s0, s.s1, s.points, s.r)) << "mpcc, scene " << k;
      ASSERT_LE(c.mpcc.size(), opt.max_faces);
    }
    ASSERT_TRUE(certified(c.full, s.s0, s.s1, s.points, s.r)) << "full, scene " << k;
    // The inscribed ellipsoid lies in the polytope.
    for (const Halfspace& h : c.full.faces)
      ASSERT_LE((c.ellipsoid.L.transpose() * h.a).norm() + h.a.dot(c.ellipsoid.d), h.b + 1e-6);
    if (c.full.size() > opt.max_faces) ++tight_budget_scenes;
    if (c.rounds > 1) ++grew;
  }
  // The campaign must exercise the budget and the multi-round inflation, and the budget may
  // only rarely be impossible to meet.
  EXPECT_GT(tight_budget_scenes, scenes / 20);
  EXPECT_GT(grew, scenes / 2);
  EXPECT_LT(not_certified, scenes / 50 + 1);
}

TEST(Ciri, RandomScenesAreCertified) {
  run_campaign(2000, 42);
}

// Long campaign: LOONG_CORRIDOR_CAMPAIGN=<scenes> (e.g. 200000).
TEST(Ciri, LongRandomCampaign) {
  const char* env = std::getenv("LOONG_CORRIDOR_CAMPAIGN");
  if (!env) GTEST_SKIP() << "set LOONG_CORRIDOR_CAMPAIGN=<scenes> to run";
  run_campaign(std::atoi(env), 4242);
}

TEST(Ciri, BadInputGivesStatus) {
  CorridorBuilder builder;
  Corridor c;
  CorridorOptions opt;
  const std::vector<Eigen::Vector3d> pts = {{0, 0.1, 0}, {2, 2, 2}};
  const Eigen::Vector3d a(-1, 0, 0), b(1, 0, 0), nan_v(std::nan(""), 0, 0);

  EXPECT_EQ(builder.build(a, b, pts, kLo, kHi, opt, c), CorridorStatus::kSeedInObstacle);
  EXPECT_EQ(c.full.size(), 0);
  EXPECT_EQ(c.mpcc.size(), 0);

  const std::vector<Eigen::Vector3d> far = {{2, 2, 2}};
  EXPECT_EQ(builder.build(nan_v, b, far, kLo, kHi, opt, c), CorridorStatus::kInvalidInput);
  const std::vector<Eigen::Vector3d> nan_pts = {{2, 2, 2}, nan_v};
  EXPECT_EQ(builder.build(a, b, nan_pts, kLo, kHi, opt, c), CorridorStatus::kInvalidInput);
  EXPECT_EQ(builder.build(a, b, far, kHi, kLo, opt, c), CorridorStatus::kInvalidInput);
  EXPECT_EQ(builder.build(a, {5, 0, 0}, far, kLo, kHi, opt, c), CorridorStatus::kSeedOutsideBounds);
  CorridorOptions neg = opt;
  neg.robot_radius = -0.1;
  EXPECT_EQ(builder.build(a, b, far, kLo, kHi, neg, c), CorridorStatus::kInvalidInput);
  neg = opt;
  neg.max_faces = 0;
  EXPECT_EQ(builder.build(a, b, far, kLo, kHi, neg, c), CorridorStatus::kInvalidInput);
}

TEST(Ciri, EmptyPointSetGivesTheBox) {
  CorridorBuilder builder;
  Corridor c;
  const std::vector<Eigen::Vector3d> none;
  CorridorOptions opt;
  opt.mvie = MvieOptions{};
  ASSERT_EQ(builder.build({-1, 0, 0}, {1, 0, 0}, none, kLo, kHi, opt, c),
            CorridorStatus::kNoObstacles);
  ASSERT_EQ(c.full.size(), 6);
  EXPECT_NEAR(c.ellipsoid.volume(), 4.0 / 3.0 * M_PI * 27.0, 1e-5);
  for (const Eigen::Vector3d& corner :
       {Eigen::Vector3d(3, 3, 3), Eigen::Vector3d(-3, 3, -3), Eigen::Vector3d(3, -3, 3)})
    EXPECT_NEAR(c.full.max_excess(corner), 0.0, 1e-12);
}

}  // namespace
}  // namespace loong::corridor

namespace loong::corridor {
namespace {

TEST(Ciri, PointSeedIsCertified) {
  // A degenerate seed (a == b) inflates from a small sphere.
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> U(-3.0, 3.0);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d p(U(rng), U(rng), U(rng));
    if (p.norm() > 0.5) pts.push_back(p);
  }
  CorridorBuilder builder;
  Corridor c;
  CorridorOptions opt;
  opt.robot_radius = 0.25;
  const Eigen::Vector3d s(0, 0, 0);
  ASSERT_EQ(builder.build(s, s, pts, kLo, kHi, opt, c), CorridorStatus::kOk);
  EXPECT_TRUE(test::certified(c.full, s, s, pts, 0.25));
  EXPECT_TRUE(test::certified(c.mpcc, s, s, pts, 0.25));
  EXPECT_GT(c.ellipsoid.volume(), 4.0 / 3.0 * M_PI * 0.25 * 0.25 * 0.25);  // beats the free ball
}

}  // namespace
}  // namespace loong::corridor
