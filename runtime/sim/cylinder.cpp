#include "sim/cylinder.hpp"

#include <algorithm>
#include <cmath>

namespace loong::sim {

std::optional<double> intersect_ray(const Cylinder& c, const Eigen::Vector3d& o,
                                    const Eigen::Vector3d& d) {
  const double ox = o.x() - c.center.x(), oy = o.y() - c.center.y();
  const double r2 = c.radius * c.radius;
  const double rho2 = ox * ox + oy * oy;
  const bool inside_radially = rho2 <= r2;
  const bool inside_vertically = o.z() >= c.z_min && o.z() <= c.z_max;
  if (inside_radially && inside_vertically) return 0.0;

  std::optional<double> best;
  auto consider = [&best](double t) {
    if (t >= 0.0 && (!best || t < *best)) best = t;
  };
  // Side: the entering root of |o_xy + t d_xy|^2 = r^2, valid only between the caps. When the
  // origin is radially inside, the ray can only enter through a cap.
  const double a = d.x() * d.x() + d.y() * d.y();
  if (!inside_radially && a > 0.0) {
    const double b = ox * d.x() + oy * d.y();  // half of the usual b
    const double disc = b * b - a * (rho2 - r2);
    if (disc >= 0.0) {
      // Numerically stable entering root (b < 0 when approaching the axis).
      const double t = (rho2 - r2) / (-b + std::sqrt(disc));
      if (b < 0.0) {
        const double z = o.z() + t * d.z();
        if (z >= c.z_min && z <= c.z_max) consider(t);
      }
    }
  }
  // Caps: crossing the cap plane inside the disc.
  auto cap = [&](double zc) {
    if (d.z() == 0.0) return;
    const double t = (zc - o.z()) / d.z();
    if (t < 0.0) return;
    const double x = ox + t * d.x(), y = oy + t * d.y();
    if (x * x + y * y <= r2) consider(t);
  };
  if (o.z() > c.z_max && d.z() < 0.0) cap(c.z_max);
  if (o.z() < c.z_min && d.z() > 0.0) cap(c.z_min);
  return best;
}

double distance_to(const Cylinder& c, const Eigen::Vector3d& p) {
  const double radial =
      std::max(std::hypot(p.x() - c.center.x(), p.y() - c.center.y()) - c.radius, 0.0);
  const double vertical = std::max({c.z_min - p.z(), p.z() - c.z_max, 0.0});
  return std::hypot(radial, vertical);
}

}  // namespace loong::sim
