// Random waypoint problems shared by the trajectory tests.
#pragma once

#include <Eigen/Core>
#include <random>

namespace loong::trajectory::testing {

struct RandomProblem {
  Eigen::Matrix3Xd waypoints;
  Eigen::VectorXd durations;
  Eigen::Vector3d v0, a0, vf, af;
};

// M segments with waypoints a few metres apart, durations in [0.3, 2] s and random boundary
// derivatives (zero when rest_to_rest).
inline RandomProblem random_problem(int m, unsigned seed, bool rest_to_rest = false) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), dur(0.3, 2.0);
  RandomProblem p;
  p.waypoints.resize(3, m + 1);
  p.waypoints.col(0) = Eigen::Vector3d(u(rng), u(rng), u(rng));
  for (int i = 1; i <= m; ++i) {
    p.waypoints.col(i) =
        p.waypoints.col(i - 1) + Eigen::Vector3d(2.0 + u(rng), 2.0 * u(rng), u(rng));
  }
  p.durations.resize(m);
  for (int i = 0; i < m; ++i) p.durations[i] = dur(rng);
  auto vec = [&](double scale) {
    return rest_to_rest ? Eigen::Vector3d::Zero().eval()
                        : Eigen::Vector3d(scale * u(rng), scale * u(rng), scale * u(rng));
  };
  p.v0 = vec(1.0);
  p.a0 = vec(2.0);
  p.vf = vec(1.0);
  p.af = vec(2.0);
  return p;
}

}  // namespace loong::trajectory::testing
