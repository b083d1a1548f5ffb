#include "validation/nlp_stage_composition.hpp"

#include <vector>

namespace loong::validation {

using Eigen::MatrixXd;
using Eigen::VectorXd;

NlpStageValues ComposedNlpStage::operator()(const double* x, const double* u, const double* p,
                                            double sigma, const double* lambda,
                                            NlpStageNeed need) const {
  const int nz = nx + nu;
  NlpStageValues v;
  v.grad = VectorXd::Zero(nz);
  v.H = MatrixXd::Zero(nz, nz);
  if (need.cost || need.grad || need.H) {
    const double* in[4] = {x, u, p, &sigma};
    double* out[3] = {need.cost ? &v.cost : nullptr, need.grad ? v.grad.data() : nullptr,
                      need.H ? v.H.data() : nullptr};
    stage_cost(in, out);
  }
  if (!(need.F || need.J || need.H)) return v;
  const bool derivatives = need.J || need.H;
  // Forward: the sub-step states, their Jacobians and C_i.
  std::vector<VectorXd> xs(static_cast<std::size_t>(steps) + 1, VectorXd(nx));
  std::vector<MatrixXd> jphi(static_cast<std::size_t>(steps), MatrixXd(nx, nz));
  std::vector<MatrixXd> c(static_cast<std::size_t>(steps) + 1, MatrixXd::Identity(nz, nz));
  xs[0] = Eigen::Map<const VectorXd>(x, nx);
  const VectorXd no_mu = VectorXd::Zero(nx);
  for (int s = 0; s < steps; ++s) {
    const auto i = static_cast<std::size_t>(s);
    const double* in[3] = {xs[i].data(), u, no_mu.data()};
    double* out[3] = {xs[i + 1].data(), derivatives ? jphi[i].data() : nullptr, nullptr};
    substep(in, out);
    if (derivatives) {
      c[i + 1] = c[i];
      c[i + 1].topRows(nx) = jphi[i] * c[i];
    }
  }
  v.F = xs.back();
  if (need.J) v.J = c.back().topRows(nx);
  if (!need.H) return v;
  // Backward adjoints, then each sub-step's curvature pulled back to (x_0, u).
  VectorXd mu = Eigen::Map<const VectorXd>(lambda, nx);
  MatrixXd hphi(nz, nz);
  for (int s = steps - 1; s >= 0; --s) {
    const auto i = static_cast<std::size_t>(s);
    const double* in[3] = {xs[i].data(), u, mu.data()};
    double* out[3] = {nullptr, nullptr, hphi.data()};
    substep(in, out);
    v.H += c[i].transpose() * hphi * c[i];
    mu = jphi[i].leftCols(nx).transpose() * mu;
  }
  v.H = 0.5 * (v.H + v.H.transpose());
  return v;
}

}  // namespace loong::validation
