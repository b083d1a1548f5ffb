// MPCC face selection: redundant faces go (LP), the budget is respected, and a point whose face
// would be dropped keeps a certificate.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "corridor/face_selection.hpp"
#include "corridor_check.hpp"

namespace loong::corridor {
namespace {

Polytope cube_with_extras() {
  Polytope p;
  add_box_faces(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1), p);  // faces 0..5
  p.add({Eigen::Vector3d::UnitX(), 5.0});                                   // 6: redundant
  p.add({Eigen::Vector3d::UnitY(), 1.0});                                   // 7: duplicate of 2
  p.add({Eigen::Vector3d(1, 1, 0).normalized(), 1.5 / std::sqrt(2.0)});     // 8: cuts a corner
  return p;
}

TEST(FaceSelection, DropsRedundantFaces) {
  const Polytope full = cube_with_extras();
  FaceSelector sel;
  Polytope out;
  FaceSelectionInput in;
  in.full = &full;
  in.max_faces = 100;
  ASSERT_TRUE(sel.select(in, out));
  EXPECT_EQ(out.size(), 7);  // 6 cube faces (one of the two +y copies) + the corner cut
  for (int i : sel.irredundant()) EXPECT_NE(i, 6);
  // Same polytope: the cut corner is outside, the cube centre and (1,0,0) inside.
  EXPECT_GT(out.max_excess(Eigen::Vector3d(1, 1, 0)), 0.3);
  EXPECT_LE(out.max_excess(Eigen::Vector3d(1, 0, 0)), 1e-12);
}

TEST(FaceSelection, BudgetKeepsCertificate) {
  const Polytope full = cube_with_extras();
  // This point is separated only by the -z face (5), which is not among the 3 nearest.
  const std::vector<Eigen::Vector3d> pts = {{0, 0, -1.3}};
  const std::vector<int> owner = {5};
  FaceSelector sel;
  Polytope out;
  FaceSelectionInput in;
  in.full = &full;
  in.points = pts;
  in.owner = owner;
  in.robot_radius = 0.2;
  in.max_faces = 3;
  ASSERT_TRUE(sel.select(in, out));
  EXPECT_EQ(out.size(), 3);
  EXPECT_TRUE(test::certified(out, in.seed_a, in.seed_b, pts, 0.2));
  bool has_minus_z = false;
  for (const Halfspace& h : out.faces)
    has_minus_z |= (h.a + Eigen::Vector3d::UnitZ()).norm() < 1e-12;
  EXPECT_TRUE(has_minus_z);
}

TEST(FaceSelection, ImpossibleBudgetIsReported) {
  // Two points on opposite sides need two faces; a budget of one cannot certify both.
  const Polytope full = cube_with_extras();
  const std::vector<Eigen::Vector3d> pts = {{0, 0, -1.3}, {0, 0, 1.3}};
  const std::vector<int> owner = {5, 4};
  FaceSelector sel;
  Polytope out;
  FaceSelectionInput in;
  in.full = &full;
  in.points = pts;
  in.owner = owner;
  in.robot_radius = 0.2;
  in.max_faces = 1;
  EXPECT_FALSE(sel.select(in, out));
  EXPECT_EQ(out.size(), 0);
}

}  // namespace
}  // namespace loong::corridor
