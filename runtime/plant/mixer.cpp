#include "plant/mixer.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace loong::plant {

Mixer::Mixer(const models::QuadrotorParams& params) {
  const int n = params.n_rotors();
  if (n < 4) throw std::invalid_argument("mixer: need at least 4 rotors, got " + std::to_string(n));
  allocation_.resize(4, n);
  allocation_.row(0).setOnes();
  allocation_.bottomRows(3) = params.torque_map();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(allocation_, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues();
  if (s.minCoeff() <= 1e-9 * s.maxCoeff()) {
    throw std::invalid_argument("mixer: allocation matrix [sum f; tau] is rank deficient");
  }
  pseudo_inverse_ = svd.matrixV() * s.cwiseInverse().asDiagonal() * svd.matrixU().transpose();
  thrust_dir_ = pseudo_inverse_.col(0);
  if (thrust_dir_.minCoeff() <= 0.0) {
    throw std::invalid_argument("mixer: collective thrust does not raise every rotor");
  }
  f_min_.resize(n);
  f_max_.resize(n);
  for (int i = 0; i < n; ++i) {
    f_min_[i] = params.rotors[static_cast<size_t>(i)].thrust_min;
    f_max_[i] = params.rotors[static_cast<size_t>(i)].thrust_max;
    if (!(f_min_[i] < f_max_[i])) {
      throw std::invalid_argument("mixer: rotor " + std::to_string(i) +
                                  " needs thrust_min < thrust_max");
    }
  }
}

void Mixer::collectiveInterval(const Eigen::VectorXd& r, double& lo, double& hi) const {
  lo = -std::numeric_limits<double>::infinity();
  hi = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    lo = std::max(lo, (f_min_[i] - r[i]) / thrust_dir_[i]);
    hi = std::min(hi, (f_max_[i] - r[i]) / thrust_dir_[i]);
  }
}

bool Mixer::feasible(const Eigen::VectorXd& r) const {
  double lo = 0.0, hi = 0.0;
  collectiveInterval(r, lo, hi);
  return lo <= hi;
}

namespace {

// Largest s in [0, 1] with ok(s) true, given ok(0) (the feasible set in s is an interval
// containing 0 because the feasible thrust set is convex).
template <class Pred>
double largestFeasibleScale(Pred ok) {
  if (ok(1.0)) return 1.0;
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (ok(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

MixerOutput Mixer::mix(double collective_thrust, const Eigen::Vector3d& torque) const {
  if (!std::isfinite(collective_thrust) || !torque.allFinite()) {
    throw std::invalid_argument("mixer: collective thrust and torque must be finite");
  }
  const Eigen::VectorXd rp =
      pseudo_inverse_.col(1) * torque.x() + pseudo_inverse_.col(2) * torque.y();
  const Eigen::VectorXd yaw = pseudo_inverse_.col(3) * torque.z();
  MixerOutput out;
  out.roll_pitch_scale = largestFeasibleScale([&](double s) { return feasible(s * rp); });
  const Eigen::VectorXd r_rp = out.roll_pitch_scale * rp;
  out.yaw_scale = largestFeasibleScale([&](double s) { return feasible(r_rp + s * yaw); });
  const Eigen::VectorXd r = r_rp + out.yaw_scale * yaw;
  double lo = 0.0, hi = 0.0;
  collectiveInterval(r, lo, hi);
  out.collective = std::clamp(collective_thrust, lo, std::max(lo, hi));
  // The clamp removes round-off of the order of 1e-16 N at active limits.
  out.thrusts = (out.collective * thrust_dir_ + r).cwiseMax(f_min_).cwiseMin(f_max_);
  return out;
}

}  // namespace loong::plant
