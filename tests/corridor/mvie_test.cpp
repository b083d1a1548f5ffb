// Maximum-volume inscribed ellipsoid against closed-form answers: a box gives the axis-aligned
// ellipsoid with the half widths as semi-axes (also after a rotation), and the MVIE of a regular
// tetrahedron is its insphere, so for an affine image x -> M x + t of it the MVIE is
// {M y / sqrt(3) + t} (MVIE commutes with affine maps).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "corridor/mvie.hpp"

namespace loong::corridor {
namespace {

Polytope rotated_box(const Eigen::Matrix3d& R, const Eigen::Vector3d& center,
                     const Eigen::Vector3d& half) {
  Polytope p;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d n = R.col(k);
    p.add({n, n.dot(center) + half(k)});
    p.add({-n, -n.dot(center) + half(k)});
  }
  return p;
}

void expect_shape(const MvieResult& r, const Eigen::Matrix3d& Q, const Eigen::Vector3d& d,
                  double tol) {
  ASSERT_EQ(r.status, MvieStatus::kOk);
  const Eigen::Matrix3d got = r.ellipsoid.L * r.ellipsoid.L.transpose();
  EXPECT_LE((got - Q).cwiseAbs().maxCoeff(), tol) << "Q got\n" << got << "\nwant\n" << Q;
  EXPECT_LE((r.ellipsoid.d - d).cwiseAbs().maxCoeff(), tol) << r.ellipsoid.d.transpose();
}

TEST(Mvie, AxisAlignedBox) {
  Polytope p;
  add_box_faces(Eigen::Vector3d(-1, -0.5, 0), Eigen::Vector3d(3, 0.5, 2), p);
  MvieSolver s;
  const MvieResult r = s.solve(p);
  expect_shape(r, Eigen::Vector3d(4.0, 0.25, 1.0).asDiagonal(), Eigen::Vector3d(1, 0, 1), 1e-6);
  EXPECT_NEAR(r.ellipsoid.volume(), 4.0 / 3.0 * M_PI * 2.0 * 0.5 * 1.0, 1e-6);
}

TEST(Mvie, RotatedBoxes) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0.2, 3.0);
  MvieSolver s;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix3d R = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    const Eigen::Vector3d half(U(rng), U(rng), U(rng));
    const Eigen::Vector3d c(10 * U(rng), -20 * U(rng), U(rng));
    const Eigen::Matrix3d Q = R * half.cwiseAbs2().asDiagonal() * R.transpose();
    expect_shape(s.solve(rotated_box(R, c, half)), Q, c, 1e-6);
  }
}

TEST(Mvie, AffineImagesOfRegularTetrahedron) {
  const Eigen::Vector3d v[4] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  std::mt19937 rng(11);
  std::normal_distribution<double> N(0.0, 1.0);
  MvieSolver s;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix3d M;
    for (int i = 0; i < 9; ++i) M(i / 3, i % 3) = N(rng);
    if (std::abs(M.determinant()) < 0.2) M += 2.0 * Eigen::Matrix3d::Identity();
    const Eigen::Vector3d t(N(rng), N(rng), N(rng));
    // Face opposite vertex i: -v_i^T x <= 1 (all other vertices give -v_i^T v_j = 1).
    Polytope p;
    const Eigen::Matrix3d Minv = M.inverse();
    for (const Eigen::Vector3d& vi : v) {
      const Eigen::Vector3d n = -(Minv.transpose() * vi);
      p.add({n.normalized(), (1.0 + n.dot(t)) / n.norm()});
    }
    const Eigen::Matrix3d Q = M * M.transpose() / 3.0;
    expect_shape(s.solve(p), Q, t, 1e-6 * (1.0 + Q.norm()));
  }
}

TEST(Mvie, WarmStartsReachTheClosedFormAnswer) {
  // The start only changes the path, not the optimum: a warm start that fits, one sticking out
  // (shrunk to fit), a thin needle (CIRI's seed), and one centred outside (ignored, Chebyshev
  // start) all give the rotated box's analytic MVIE. The gap tolerance of the default options
  // bounds the error as in RotatedBoxes.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0.2, 3.0);
  MvieSolver s;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix3d R = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    const Eigen::Vector3d half(U(rng), U(rng), U(rng));
    const Eigen::Vector3d c(U(rng), -U(rng), 5.0 * U(rng));
    const Polytope p = rotated_box(R, c, half);
    const Eigen::Matrix3d Q = R * half.cwiseAbs2().asDiagonal() * R.transpose();
    const double hmin = half.minCoeff();
    Ellipsoid inside, sticking_out, needle, outside;
    inside.L = 0.3 * hmin * Eigen::Matrix3d::Identity();
    inside.d = c + R * (0.4 * half.cwiseProduct(Eigen::Vector3d(0.5, -0.5, 0.2)));
    sticking_out.L = 10.0 * half.maxCoeff() * Eigen::Matrix3d::Identity();
    sticking_out.L(2, 0) = 3.0;
    sticking_out.d = c;
    needle.L = Eigen::Vector3d(half(0), 1e-3, 1e-3).asDiagonal();
    needle.L = (R * needle.L * needle.L.transpose() * R.transpose()).llt().matrixL();
    needle.d = c;
    outside.L = inside.L;
    outside.d = c + R * (2.0 * half);
    for (const Ellipsoid* e : {&inside, &sticking_out, &needle, &outside})
      expect_shape(s.solve(p, {}, e), Q, c, 1e-6);
  }
}

TEST(Mvie, InscribedInEveryFace) {
  // A random polytope (box cut by random planes through its interior): the ellipsoid must satisfy
  // |L^T a| + a^T d <= b for every face, and touch at least three faces (volume is maximal).
  std::mt19937 rng(5);
  std::normal_distribution<double> N(0.0, 1.0);
  MvieSolver s;
  for (int trial = 0; trial < 20; ++trial) {
    Polytope p;
    add_box_faces(Eigen::Vector3d(-2, -2, -2), Eigen::Vector3d(2, 2, 2), p);
    for (int i = 0; i < 12; ++i) {
      const Eigen::Vector3d n = Eigen::Vector3d(N(rng), N(rng), N(rng)).normalized();
      p.add({n, 0.5 + std::abs(N(rng))});
    }
    const MvieResult r = s.solve(p);
    ASSERT_EQ(r.status, MvieStatus::kOk);
    int touching = 0;
    for (const Halfspace& h : p.faces) {
      const double slack = h.b - h.a.dot(r.ellipsoid.d) - (r.ellipsoid.L.transpose() * h.a).norm();
      EXPECT_GE(slack, -1e-12);
      if (slack < 1e-6) ++touching;
    }
    EXPECT_GE(touching, 3);
  }
}

TEST(Mvie, BadPolytopesGiveStatus) {
  MvieSolver s;
  Polytope half_space;
  half_space.add({Eigen::Vector3d::UnitX(), 1.0});
  EXPECT_EQ(s.solve(half_space).status, MvieStatus::kUnbounded);

  Polytope empty;
  add_box_faces(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1), empty);
  empty.add({Eigen::Vector3d::UnitX(), -0.5});
  EXPECT_EQ(s.solve(empty).status, MvieStatus::kNoInterior);

  Polytope nan_face;
  add_box_faces(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1), nan_face);
  nan_face.faces[2].b = std::nan("");
  EXPECT_EQ(s.solve(nan_face).status, MvieStatus::kInvalidInput);
  EXPECT_EQ(s.solve(Polytope{}).status, MvieStatus::kInvalidInput);
}

}  // namespace
}  // namespace loong::corridor
