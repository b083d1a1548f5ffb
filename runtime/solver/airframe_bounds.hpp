#pragma once
// The MPCC's boxes of an airframe (the same numbers the generator puts into the solver) as
// per-component vectors, unbounded components at +-infinity: what closed-loop checks and the
// simulator compare flown states and commands with.
#include <vector>

#include "airframe/airframe.hpp"

namespace loong::solver {

struct MpccBoxes {
  std::vector<double> x_lo, x_hi, u_lo, u_hi;
};

MpccBoxes mpcc_boxes(const airframe::Airframe& airframe);

}  // namespace loong::solver
