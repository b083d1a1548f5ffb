#include "scenario/mission.hpp"

#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

namespace loong::scenario {

namespace {

std::string format_point(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

void require_free(const char* name, const Eigen::Vector3d& p, const sim::World& world,
                  double robot_radius) {
  if (!p.allFinite()) throw std::invalid_argument(std::string(name) + " is not finite");
  const double d = world.distance(p);
  if (d <= robot_radius) {
    std::ostringstream s;
    s << name << " " << format_point(p) << " is inside an obstacle: clearance " << d
      << " m <= robot radius " << robot_radius << " m (" << world.describe() << ")";
    throw std::invalid_argument(s.str());
  }
}

}  // namespace

double heading_to_goal(const Eigen::Vector3d& start, const Eigen::Vector3d& goal) {
  const Eigen::Vector2d d = (goal - start).head<2>();
  return d.norm() > 0.0 ? std::atan2(d.y(), d.x()) : 0.0;
}

void validate_mission(const Mission& m, const sim::World& world, double robot_radius) {
  if (!std::isfinite(m.yaw)) throw std::invalid_argument("start yaw is not finite");
  require_free("start", m.start, world, robot_radius);
  require_free("goal", m.goal, world, robot_radius);
  if ((m.goal - m.start).norm() < 1e-6)
    throw std::invalid_argument("goal " + format_point(m.goal) + " equals the start");
}

std::vector<Mission> make_trials(const Mission& nominal, int trials, std::uint64_t seed,
                                 const StartPerturbation& pert, const sim::World& world,
                                 double robot_radius) {
  if (trials < 1) throw std::invalid_argument("trials must be >= 1");
  if (!(pert.start_radius >= 0.0) || !(pert.yaw_range >= 0.0))
    throw std::invalid_argument("start perturbation radius and yaw range must be >= 0");
  if (trials == 1) return {nominal};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Mission> out;
  for (int t = 0; t < trials; ++t) {
    Mission m = nominal;
    int attempt = 0;
    for (;; ++attempt) {
      if (attempt == 100)
        throw std::runtime_error("no obstacle-free start within " +
                                 std::to_string(pert.start_radius) + " m of the start");
      // sqrt of a uniform radius fraction: uniform over the disc's area.
      const double r = pert.start_radius * std::sqrt(unit(rng));
      const double phi = 2.0 * 3.14159265358979323846 * unit(rng);
      m.start = nominal.start + Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), 0.0);
      m.yaw = nominal.yaw + pert.yaw_range * (2.0 * unit(rng) - 1.0);
      if (world.distance(m.start) > robot_radius) break;
    }
    out.push_back(m);
  }
  return out;
}

}  // namespace loong::scenario
