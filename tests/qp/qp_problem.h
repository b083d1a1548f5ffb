// Run-time-dimensioned copy of an OCP QP (same row-major layout as the C solver's arrays), a
// random generator with a known feasible point, and a thin owner of a C solver instance.
#pragma once

#include <cstddef>
#include <memory>
#include <random>
#include <vector>

#include "qp_instance.h"

namespace loong::qp_test {

struct Problem {
  const qp_instance* inst = nullptr;
  std::vector<double> x0, A, B, c, Q, S, R, q, r, lbu, ubu, lbx, ubx, D, d, zl, Zl;
  std::vector<unsigned char> mask_lbu, mask_ubu, mask_lbx, mask_ubx, mask_g;

  explicit Problem(const qp_instance* instance);
  int nx() const { return inst->nx; }
  int nu() const { return inst->nu; }
  int n() const { return inst->n; }
  int nbx() const { return inst->nbx; }
  int ng() const { return inst->ng; }
  int ngc() const { return inst->ngc; }
  int ngs() const { return inst->g_last - inst->g_first + 1; }
  bool has_g(int k) const { return inst->ng > 0 && k >= inst->g_first && k <= inst->g_last; }
  // Element accessors (k = stage; general rows use the stage k, not k - g_first).
  double& a(int k, int i, int j) { return A[(k * nx() + i) * nx() + j]; }
  double& b(int k, int i, int j) { return B[(k * nx() + i) * nu() + j]; }
  double& qm(int k, int i, int j) { return Q[(k * nx() + i) * nx() + j]; }
  double& sm(int k, int i, int j) { return S[(k * nu() + i) * nx() + j]; }
  double& rm(int k, int i, int j) { return R[(k * nu() + i) * nu() + j]; }
  double& dm(int k, int i, int j) {
    return D[((k - inst->g_first) * inst->ng_a + i) * inst->ngc_a + j];
  }
  std::size_t g_at(int k, int i) const {
    return static_cast<std::size_t>((k - inst->g_first) * inst->ng_a + i);
  }
  std::size_t bx_at(int k, int i) const { return static_cast<std::size_t>(k * inst->nbx_a + i); }
  std::size_t u_at(int k, int i) const { return static_cast<std::size_t>(k * nu() + i); }
  double av(int k, int i, int j) const { return A[(k * nx() + i) * nx() + j]; }
  double bv(int k, int i, int j) const { return B[(k * nx() + i) * nu() + j]; }
  // Symmetric reads from the lower triangle, as the solver does.
  double qsym(int k, int i, int j) const {
    return i >= j ? Q[(k * nx() + i) * nx() + j] : Q[(k * nx() + j) * nx() + i];
  }
  double rsym(int k, int i, int j) const {
    return i >= j ? R[(k * nu() + i) * nu() + j] : R[(k * nu() + j) * nu() + i];
  }
  double sv(int k, int i, int j) const { return S[(k * nu() + i) * nx() + j]; }
  double dv(int k, int i, int j) const {
    return D[((k - inst->g_first) * inst->ng_a + i) * inst->ngc_a + j];
  }
};

struct Solution {
  int status = -1, iter = 0;
  double res_stat = 0, res_eq = 0, res_ineq = 0, res_comp = 0, mu = 0;
  std::vector<double> x, u, pi, lam_lbu, lam_ubu, lam_lbx, lam_ubx, lam_g, s, lam_s;
};

struct RandomOptions {
  double enable_probability = 0.85;  // per bound / row
  bool psd_state_hessian = false;    // rank-deficient Q (R stays PD)
  double zero_l2_probability = 0.2;  // soft rows with Zl = 0 (pure L1)
};

// Random PD/PSD costs, random stable-ish dynamics, bounds built around a random feasible
// trajectory (so the hard constraints are feasible), linear costs large enough to activate some.
Problem random_problem(const qp_instance* inst, std::mt19937& rng, const RandomOptions& opt = {});

// Owns the solver struct of one instance (caller-owned memory, as an embedder would).
class Solver {
 public:
  explicit Solver(const qp_instance* inst);
  void load(const Problem& p);  // copies data (solution/warm start left as is)
  int solve();
  Solution read() const;
  void write_solution(const Solution& s);  // to seed a warm start
  qp_view& view() { return view_; }
  void* raw() { return mem_.get(); }  // the solver struct, for the instance's C entry points

 private:
  const qp_instance* inst_;
  std::unique_ptr<std::max_align_t[]> mem_;
  qp_view view_{};
};

}  // namespace loong::qp_test
