#include "mvie.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace loong::corridor {

namespace {
// z = [d(3), L00, L10, L11, L20, L21, L22]
constexpr int kDiag[3] = {3, 5, 8};

Eigen::Matrix3d unpack_L(const Eigen::Matrix<double, 9, 1>& z) {
  Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
  L(0, 0) = z(3);
  L(1, 0) = z(4);
  L(1, 1) = z(5);
  L(2, 0) = z(6);
  L(2, 1) = z(7);
  L(2, 2) = z(8);
  return L;
}

// Row and column in L of the q-th L entry of z (z(3 + q)); u = L^T a has du_col/dL(row,col) =
// a_row.
constexpr int kRow[6] = {0, 1, 1, 2, 2, 2};
constexpr int kCol[6] = {0, 0, 1, 0, 1, 2};

// Solves H x = -g by a Cholesky factor of the lower triangle of H, built in a copy so the caller
// can fall back to LDLT on the original. Fixed 9 x 9 loops unroll; Eigen's LLT goes through its
// dynamic-block kernel here. False when H is not numerically positive definite.
bool cholesky_solve(Eigen::Matrix<double, 9, 9> H, const Eigen::Matrix<double, 9, 1>& g,
                    Eigen::Matrix<double, 9, 1>& x) {
  for (int c = 0; c < 9; ++c) {
    double diag = H(c, c);
    for (int k = 0; k < c; ++k) diag -= H(c, k) * H(c, k);
    if (!(diag > 0.0)) return false;
    const double l = std::sqrt(diag);
    H(c, c) = l;
    for (int r = c + 1; r < 9; ++r) {
      double v = H(r, c);
      for (int k = 0; k < c; ++k) v -= H(r, k) * H(c, k);
      H(r, c) = v / l;
    }
  }
  for (int r = 0; r < 9; ++r) {  // L y = -g
    double v = -g(r);
    for (int k = 0; k < r; ++k) v -= H(r, k) * x(k);
    x(r) = v / H(r, r);
  }
  for (int r = 8; r >= 0; --r) {  // L^T x = y
    double v = x(r);
    for (int k = r + 1; k < 9; ++k) v -= H(k, r) * x(k);
    x(r) = v / H(r, r);
  }
  return true;
}
}  // namespace

double Ellipsoid::volume() const {
  return 4.0 / 3.0 * std::numbers::pi * std::abs(L(0, 0) * L(1, 1) * L(2, 2));
}

double Ellipsoid::normalized_distance(const Eigen::Vector3d& p) const {
  return L.triangularView<Eigen::Lower>().solve(p - d).norm();
}

const char* to_string(MvieStatus s) {
  switch (s) {
    case MvieStatus::kOk:
      return "ok";
    case MvieStatus::kMaxIterations:
      return "max_iterations";
    case MvieStatus::kNoInterior:
      return "no_interior";
    case MvieStatus::kUnbounded:
      return "unbounded";
    case MvieStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

double MvieSolver::barrier(const Vec9& z, double t) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (!(z(3) > 0.0) || !(z(5) > 0.0) || !(z(8) > 0.0)) return kInf;
  const Eigen::Matrix3d L = unpack_L(z);
  const Eigen::Vector3d d = z.head<3>();
  // sum log s_i as logs of products of 8 slacks: far fewer log calls, and 8 slacks in (1e-30, 1e30)
  // cannot under- or overflow a double.
  double phi = -t * std::log(z(3) * z(5) * z(8));
  double product = 1.0;
  for (std::size_t i = 0; i < a_.size(); ++i) {
    const double s = b_[i] - a_[i].dot(d) - (L.transpose() * a_[i]).norm();
    if (!(s > 0.0)) return kInf;
    product *= s;
    if (i % 8 == 7) {
      phi -= std::log(product);
      product = 1.0;
    }
  }
  return phi - std::log(product);
}

bool MvieSolver::warm_start_point(const Polytope& p, const Ellipsoid& e, Vec9& z) const {
  if (!e.L.allFinite() || !e.d.allFinite() || !(e.L(0, 0) > 0.0) || !(e.L(1, 1) > 0.0) ||
      !(e.L(2, 2) > 0.0))
    return false;
  // Largest scale s <= 1 of L keeping (s L, d) inside every face: s_i = (b_i - a_i^T d) / |L^T
  // a_i|.
  double scale = 1.0;
  for (const Halfspace& h : p.faces) {
    const double margin = h.b - h.a.dot(e.d);
    if (!(margin > 0.0)) return false;  // centre not strictly inside: no warm start
    scale = std::min(scale, margin / (e.L.transpose() * h.a).norm());
  }
  // Back off from the binding faces (a start on the boundary has an infinite barrier); a start
  // squeezed far below the old ellipsoid is no better than the Chebyshev ball.
  scale *= 0.9;
  if (!(scale > 1e-3)) return false;
  z.head<3>().setZero();
  z(3) = scale * e.L(0, 0);
  z(4) = scale * e.L(1, 0);
  z(5) = scale * e.L(1, 1);
  z(6) = scale * e.L(2, 0);
  z(7) = scale * e.L(2, 1);
  z(8) = scale * e.L(2, 2);
  return true;
}

MvieResult MvieSolver::solve(const Polytope& p, const MvieOptions& options,
                             const Ellipsoid* warm_start) {
  MvieResult out;
  if (p.size() == 0 || !(options.gap_tolerance > 0.0) || !(options.t_growth > 1.0)) return out;
  for (const Halfspace& h : p.faces)
    if (!h.a.allFinite() || !std::isfinite(h.b) || !(h.a.norm() > 0.0)) return out;

  // Start point: the warm-start ellipsoid shrunk until strictly feasible, else the Chebyshev ball
  // at half radius (one LP). The iterate works relative to the start centre with unit normals:
  // well scaled whatever the frame.
  Eigen::Vector3d origin;
  Vec9 z = Vec9::Zero();
  if (!(warm_start != nullptr && warm_start_point(p, *warm_start, z))) {
    const ChebyshevBall ball = cheb_.center(p);
    if (ball.status == ChebyshevStatus::kUnbounded) {
      out.status = MvieStatus::kUnbounded;
      return out;
    }
    if (ball.status != ChebyshevStatus::kOk) {
      out.status = ball.status == ChebyshevStatus::kEmpty ? MvieStatus::kNoInterior
                                                          : MvieStatus::kInvalidInput;
      return out;
    }
    z = Vec9::Zero();
    for (int j : kDiag) z(j) = 0.5 * ball.radius;
    origin = ball.center;
  } else {
    origin = warm_start->d;
  }

  a_.clear();
  b_.clear();
  for (const Halfspace& h : p.faces) {
    const double n = h.a.norm();
    a_.push_back(h.a / n);
    b_.push_back((h.b - h.a.dot(origin)) / n);
  }
  const double m = static_cast<double>(a_.size());

  double t = 1.0;
  int steps = 0;
  bool converged = false;
  while (steps < options.max_newton_steps) {
    // Centring: Newton's method on phi_t.
    while (steps < options.max_newton_steps) {
      const Eigen::Matrix3d L = unpack_L(z);
      const Eigen::Vector3d d = z.head<3>();
      Vec9 g = Vec9::Zero();
      Eigen::Matrix<double, 9, 9> H = Eigen::Matrix<double, 9, 9>::Zero();
      for (int j : kDiag) {
        g(j) -= t / z(j);  // (lower triangle of H only, see below)
        H(j, j) += t / (z(j) * z(j));
      }
      for (std::size_t i = 0; i < a_.size(); ++i) {
        const Eigen::Vector3d& a = a_[i];
        const Eigen::Vector3d u = L.transpose() * a;
        const double un = u.norm();
        const double inv_s = 1.0 / (b_[i] - a.dot(d) - un);
        // grad of (a^T d + |u|): a for d; a_row * u_col / |u| for L(row, col). Its Hessian is
        // zero in d and a_row a_row' P(col, col') in L with P = (I - u u^T/|u|^2) / |u|.
        Vec9 gi;
        gi.head<3>() = a;
        for (int q = 0; q < 6; ++q) gi(3 + q) = a(kRow[q]) * u(kCol[q]) / un;
        const Eigen::Matrix3d P =
            (Eigen::Matrix3d::Identity() - u * u.transpose() / (un * un)) * (inv_s / un);
        g += gi * inv_s;
        // -log s contributes grad grad^T / s^2 + hess / s; LLT and LDLT read the lower triangle
        // only.
        const Vec9 gs = gi * inv_s;
        for (int c = 0; c < 9; ++c)
          for (int r = c; r < 9; ++r) H(r, c) += gs(r) * gs(c);
        for (int qc = 0; qc < 6; ++qc)
          for (int qr = qc; qr < 6; ++qr)
            H(3 + qr, 3 + qc) += a(kRow[qr]) * a(kRow[qc]) * P(kCol[qr], kCol[qc]);
      }
      // H is positive definite on the domain (strictly convex barrier of a bounded polytope):
      // Cholesky, with the pivoting LDLT only as a fallback when rounding breaks it.
      Vec9 dz;
      if (!cholesky_solve(H, g, dz)) dz = H.ldlt().solve(-g);
      const double decrement2 = -g.dot(dz);
      ++steps;
      if (!dz.allFinite()) break;
      if (decrement2 * 0.5 < options.centering_tolerance) break;
      const double phi0 = barrier(z, t);
      double alpha = 1.0;
      bool moved = false;
      for (int ls = 0; ls < 60; ++ls, alpha *= 0.5) {
        const Vec9 zn = z + alpha * dz;
        if (zn == z) break;  // step below the resolution of z: centred as well as doubles allow
        if (barrier(zn, t) <= phi0 - 0.25 * alpha * decrement2) {
          z = zn;
          moved = true;
          break;
        }
      }
      if (!moved) break;  // at machine precision of phi_t
    }
    if (m / t < options.gap_tolerance) {
      converged = true;
      break;
    }
    t *= options.t_growth;
  }

  out.ellipsoid.L = unpack_L(z);
  out.ellipsoid.d = z.head<3>() + origin;
  out.newton_steps = steps;
  out.status = converged ? MvieStatus::kOk : MvieStatus::kMaxIterations;
  return out;
}

}  // namespace loong::corridor
