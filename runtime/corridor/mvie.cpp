#include "mvie.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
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

MvieResult MvieSolver::solve(const Polytope& p, const MvieOptions& options) {
  MvieResult out;
  if (p.size() == 0 || !(options.gap_tolerance > 0.0) || !(options.t_growth > 1.0)) return out;
  for (const Halfspace& h : p.faces)
    if (!h.a.allFinite() || !std::isfinite(h.b) || !(h.a.norm() > 0.0)) return out;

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

  // Work relative to the Chebyshev centre with unit normals: well scaled whatever the frame.
  a_.clear();
  b_.clear();
  for (const Halfspace& h : p.faces) {
    const double n = h.a.norm();
    a_.push_back(h.a / n);
    b_.push_back((h.b - h.a.dot(ball.center)) / n);
  }
  const double m = static_cast<double>(a_.size());

  Vec9 z = Vec9::Zero();
  for (int j : kDiag) z(j) = 0.5 * ball.radius;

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
        // -log s contributes grad grad^T / s^2 + hess / s; LDLT reads the lower triangle only.
        const Vec9 gs = gi * inv_s;
        for (int c = 0; c < 9; ++c)
          for (int r = c; r < 9; ++r) H(r, c) += gs(r) * gs(c);
        for (int qc = 0; qc < 6; ++qc)
          for (int qr = qc; qr < 6; ++qr)
            H(3 + qr, 3 + qc) += a(kRow[qr]) * a(kRow[qc]) * P(kCol[qr], kCol[qc]);
      }
      const Vec9 dz = H.ldlt().solve(-g);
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
  out.ellipsoid.d = z.head<3>() + ball.center;
  out.newton_steps = steps;
  out.status = converged ? MvieStatus::kOk : MvieStatus::kMaxIterations;
  return out;
}

}  // namespace loong::corridor
