// The data-set cache of `loong train-timealloc --dataset FILE` (text):
//
//   loong-timealloc-dataset-v1
//   k  waypoints 3(k+1) (column-major x y z per point)  v0 (3)  a0 (3)  durations (k)
//   ... one sample per line
//
// Written sample by sample while solving (an interrupted run keeps its solves). The reader is
// strict and its memory bounded by the text: the header line exactly; per line a segment count
// k in 1..kMaxDatasetSegments and exactly 1 + 3(k+1) + 6 + k finite decimal numbers (durations
// > 0); blank lines skipped; anything else is a std::runtime_error naming the origin, the line
// and the reason.
#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "trajectory/time_allocation_dataset.hpp"

namespace loong::trajectory {

inline constexpr const char* kDatasetHeader = "loong-timealloc-dataset-v1";
inline constexpr int kMaxDatasetSegments = 1000;

// One sample as one line (17 significant digits: a write/read round trip is exact).
void write_dataset_sample(std::ostream& out, const TimeAllocationSample& s);

// At most `limit` samples of the text of a data-set file (`origin` names it in errors).
std::vector<TimeAllocationSample> parse_time_allocation_dataset(std::string_view text,
                                                                const std::string& origin,
                                                                std::size_t limit);

}  // namespace loong::trajectory
