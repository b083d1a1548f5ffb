// Weights file of the time-allocation MLP (compact, little-endian, float32):
//
//   offset  size  field
//   0       8     magic "LOONGTA1"
//   8       4     uint32 format version (1)
//   12      4     uint32 max_segments M
//   16      4     uint32 hidden units H
//   20      4     uint32 num_inputs (must equal 6 + 3 M)
//   24      8     uint64 num_parameters (must equal H(n_in+1) + H(H+1) + M(H+1))
//   32      4*n_in    float32 normalisation mean
//   ...     4*n_in    float32 normalisation inverse standard deviation
//   ...     4*P       float32 parameters, order W1 b1 W2 b2 W3 b3, matrices column-major
//
// float32 halves the file (the 2 x 512 network is ~1.2 MB); the rounding (relative 6e-8) is far
// below the network's own error. The loader checks magic, version, sizes, the exact file length
// and finiteness, and throws std::runtime_error naming the file and the problem.
#pragma once

#include <string>
#include <string_view>

#include "trajectory/time_allocation_mlp.hpp"

namespace loong::trajectory {

void save_time_allocation_weights(const TimeAllocationMlp& net, const std::string& path);

TimeAllocationMlp load_time_allocation_weights(const std::string& path);
// The same from the bytes of a file in memory; `origin` names it in error messages. Nothing is
// allocated for the network before the header's sizes are bounded (max_segments <= 1000, hidden
// <= 8192) and the byte count matches them exactly.
TimeAllocationMlp parse_time_allocation_weights(std::string_view bytes, const std::string& origin);

}  // namespace loong::trajectory
