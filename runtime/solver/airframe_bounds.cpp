#include "solver/airframe_bounds.hpp"

#include <limits>

#include "models/quadrotor.hpp"

namespace loong::solver {

MpccBoxes mpcc_boxes(const airframe::Airframe& af) {
  const double inf = std::numeric_limits<double>::infinity();
  const int nr = af.params.n_rotors();
  const models::StateLayout L(nr);
  MpccBoxes b;
  b.x_lo.assign(af.params.nx(), -inf);
  b.x_hi.assign(af.params.nx(), inf);
  b.u_lo.assign(af.params.nu(), -inf);
  b.u_hi.assign(af.params.nu(), inf);
  for (int i = 0; i < 3; ++i) {
    b.x_lo[L.w + i] = -af.limits.body_rate_max[i];
    b.x_hi[L.w + i] = af.limits.body_rate_max[i];
  }
  for (int i = 0; i < nr; ++i) {
    b.x_lo[L.f + i] = af.params.rotors[i].thrust_min;
    b.x_hi[L.f + i] = af.params.rotors[i].thrust_max;
    b.u_lo[i] = -af.limits.thrust_rate_max;
    b.u_hi[i] = af.limits.thrust_rate_max;
  }
  b.x_lo[L.v_theta] = 0.0;
  b.x_hi[L.v_theta] = af.limits.progress_speed_max;
  b.u_lo[nr] = -af.limits.progress_accel_max;
  b.u_hi[nr] = af.limits.progress_accel_max;
  return b;
}

}  // namespace loong::solver
