// "Nice" axis ticks: steps of 1, 2 or 5 times a power of ten (Heckbert's rule), covering a
// data range with about `target` ticks.
#pragma once

#include <string>
#include <vector>

namespace loong::plot {

struct Ticks {
  double lo = 0.0, hi = 1.0;  // axis range, widened to whole steps
  double step = 0.1;
  std::vector<double> values;  // lo, lo + step, ..., hi
};

// Degenerate ranges (lo == hi) are widened around the value. Throws std::invalid_argument for
// non-finite input or lo > hi.
Ticks nice_ticks(double lo, double hi, int target = 6);

// Tick label with just enough decimals for `step` (e.g. step 0.25 -> "1.25", step 10 -> "20").
std::string tick_label(double value, double step);

}  // namespace loong::plot
