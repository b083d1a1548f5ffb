#include "plot/colormap.hpp"

#include <algorithm>
#include <cmath>

#include "plot/svg.hpp"

namespace loong::plot {

std::string viridis(double u) {
  // viridis at 0, 0.25, 0.5, 0.75, 1 (sRGB, 0..255).
  static constexpr double kStops[5][3] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  if (!std::isfinite(u)) u = 0.0;
  u = std::clamp(u, 0.0, 1.0);
  const double s = u * 4.0;
  const int i = std::min(static_cast<int>(s), 3);
  const double w = s - i;
  double c[3];
  for (int k = 0; k < 3; ++k) c[k] = ((1.0 - w) * kStops[i][k] + w * kStops[i + 1][k]) / 255.0;
  return rgb_hex(c[0], c[1], c[2]);
}

}  // namespace loong::plot
