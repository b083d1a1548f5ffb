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

// Jacobian of u = L^T a with respect to the six entries of L.
Eigen::Matrix<double, 3, 6> jacobian_u(const Eigen::Vector3d& a) {
  Eigen::Matrix<double, 3, 6> J = Eigen::Matrix<double, 3, 6>::Zero();
  J(0, 0) = a(0);
  J(0, 1) = a(1);
  J(0, 3) = a(2);
  J(1, 2) = a(1);
  J(1, 4) = a(2);
  J(2, 5) = a(2);
  return J;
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
  double phi = 0.0;
  for (int j : kDiag) {
    if (!(z(j) > 0.0)) return std::numeric_limits<double>::infinity();
    phi -= t * std::log(z(j));
  }
  const Eigen::Matrix3d L = unpack_L(z);
  const Eigen::Vector3d d = z.head<3>();
  for (std::size_t i = 0; i < a_.size(); ++i) {
    const double s = b_[i] - a_[i].dot(d) - (L.transpose() * a_[i]).norm();
    if (!(s > 0.0)) return std::numeric_limits<double>::infinity();
    phi -= std::log(s);
  }
  return phi;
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
        g(j) -= t / z(j);
        H(j, j) += t / (z(j) * z(j));
      }
      for (std::size_t i = 0; i < a_.size(); ++i) {
        const Eigen::Vector3d u = L.transpose() * a_[i];
        const double un = u.norm();
        const double s = b_[i] - a_[i].dot(d) - un;
        const Eigen::Matrix<double, 3, 6> J = jacobian_u(a_[i]);
        // grad of (a^T d + |u|); -log s contributes grad/s and grad grad^T/s^2 + hess/s.
        Vec9 gi;
        gi.head<3>() = a_[i];
        gi.tail<6>() = J.transpose() * (u / un);
        const Eigen::Matrix3d P =
            (Eigen::Matrix3d::Identity() - u * u.transpose() / (un * un)) / un;
        g += gi / s;
        H.noalias() += gi * gi.transpose() / (s * s);
        H.bottomRightCorner<6, 6>().noalias() += J.transpose() * P * J / s;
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
