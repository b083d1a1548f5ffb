// Perceptually ordered colour map for scalar-coloured lines (speed along a trajectory).
#pragma once

#include <string>

namespace loong::plot {

// Viridis-like: piecewise-linear through five samples of matplotlib's viridis (dark purple at
// 0, yellow at 1); u is clamped to [0, 1], NaN maps to 0. Returns "#rrggbb".
std::string viridis(double u);

}  // namespace loong::plot
