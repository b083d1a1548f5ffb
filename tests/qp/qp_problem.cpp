#include "qp_problem.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace loong::qp_test {

namespace {
std::size_t sz(int n) {
  return static_cast<std::size_t>(n);
}

template <class T>
void copy_to(const std::vector<T>& v, T* dst) {
  std::memcpy(dst, v.data(), v.size() * sizeof(T));
}
template <class T>
void copy_from(const T* src, std::vector<T>& v, std::size_t n) {
  v.assign(src, src + n);
}
}  // namespace

Problem::Problem(const qp_instance* instance) : inst(instance) {
  const int nx = inst->nx, nu = inst->nu, n = inst->n, ngs = inst->g_last - inst->g_first + 1;
  x0.assign(sz(nx), 0.0);
  A.assign(sz(n * nx * nx), 0.0);
  B.assign(sz(n * nx * nu), 0.0);
  c.assign(sz(n * nx), 0.0);
  Q.assign(sz((n + 1) * nx * nx), 0.0);
  S.assign(sz(n * nu * nx), 0.0);
  R.assign(sz(n * nu * nu), 0.0);
  q.assign(sz((n + 1) * nx), 0.0);
  r.assign(sz(n * nu), 0.0);
  lbu.assign(sz(n * nu), 0.0);
  ubu.assign(sz(n * nu), 0.0);
  mask_lbu.assign(sz(n * nu), 0);
  mask_ubu.assign(sz(n * nu), 0);
  lbx.assign(sz((n + 1) * inst->nbx_a), 0.0);
  ubx.assign(sz((n + 1) * inst->nbx_a), 0.0);
  mask_lbx.assign(sz((n + 1) * inst->nbx_a), 0);
  mask_ubx.assign(sz((n + 1) * inst->nbx_a), 0);
  D.assign(sz(ngs * inst->ng_a * inst->ngc_a), 0.0);
  d.assign(sz(ngs * inst->ng_a), 0.0);
  zl.assign(sz(ngs * inst->ng_a), 0.0);
  Zl.assign(sz(ngs * inst->ng_a), 0.0);
  mask_g.assign(sz(ngs * inst->ng_a), 0);
}

Problem random_problem(const qp_instance* inst, std::mt19937& rng, const RandomOptions& opt) {
  Problem p(inst);
  std::normal_distribution<double> N01(0.0, 1.0);
  std::uniform_real_distribution<double> U01(0.0, 1.0);
  auto uni = [&](double lo, double hi) { return lo + (hi - lo) * U01(rng); };
  auto enabled = [&]() -> unsigned char { return U01(rng) < opt.enable_probability ? 1 : 0; };
  const int nx = p.nx(), nu = p.nu(), n = p.n(), nz = nx + nu;

  for (auto& v : p.x0) v = N01(rng);
  const double scale = 0.25 / std::sqrt(static_cast<double>(nx));
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < nx; ++i) {
      for (int j = 0; j < nx; ++j) p.a(k, i, j) = (i == j ? 0.85 : 0.0) + scale * N01(rng);
      for (int j = 0; j < nu; ++j) p.b(k, i, j) = 0.5 * N01(rng);
      p.c[sz(k * nx + i)] = 0.1 * N01(rng);
    }
    // An instance with a declared A/B sparsity accepts only those nonzeros.
    if (inst->a_pattern != nullptr) {
      std::vector<double> keep(static_cast<std::size_t>(nx * nx), 0.0);
      for (int e = 0; e < inst->a_nnz; ++e) {
        const int i = inst->a_pattern[e][0], j = inst->a_pattern[e][1];
        keep[sz(i * nx + j)] = p.a(k, i, j);
      }
      for (int i = 0; i < nx; ++i)
        for (int j = 0; j < nx; ++j) p.a(k, i, j) = keep[sz(i * nx + j)];
    }
    if (inst->b_pattern != nullptr) {
      std::vector<double> keep(static_cast<std::size_t>(nx * nu), 0.0);
      for (int e = 0; e < inst->b_nnz; ++e) {
        const int i = inst->b_pattern[e][0], j = inst->b_pattern[e][1];
        keep[sz(i * nu + j)] = p.b(k, i, j);
      }
      for (int i = 0; i < nx; ++i)
        for (int j = 0; j < nu; ++j) p.b(k, i, j) = keep[sz(i * nu + j)];
    }
  }
  // Stage Hessians [Q S'; S R] = G G' / nz + diag: PD, or PSD in the state block.
  for (int k = 0; k <= n; ++k) {
    const int rank = opt.psd_state_hessian ? std::max(1, nx / 2) : nz;
    std::vector<double> G(sz(nz * rank));
    for (auto& v : G) v = N01(rng);
    auto h = [&](int i, int j) {
      double s = 0.0;
      for (int l = 0; l < rank; ++l) s += G[sz(i * rank + l)] * G[sz(j * rank + l)];
      return s / nz;
    };
    const double eps_x = opt.psd_state_hessian ? 0.0 : 0.05;
    for (int i = 0; i < nx; ++i) {
      for (int j = 0; j <= i; ++j) p.qm(k, i, j) = h(i, j) + (i == j ? eps_x : 0.0);
      for (int j = i + 1; j < nx; ++j) p.qm(k, i, j) = 1e300;  // upper triangle must be ignored
      p.q[sz(k * nx + i)] = 2.0 * N01(rng);
    }
    if (k == n) break;
    for (int i = 0; i < nu; ++i) {
      for (int j = 0; j <= i; ++j) p.rm(k, i, j) = h(nx + i, nx + j) + (i == j ? 0.3 : 0.0);
      for (int j = i + 1; j < nu; ++j) p.rm(k, i, j) = -1e300;
      for (int j = 0; j < nx; ++j) p.sm(k, i, j) = h(nx + i, j);
      p.r[sz(k * nu + i)] = 2.0 * N01(rng);
    }
  }
  // A feasible trajectory, bounds around it.
  std::vector<double> xf(sz((n + 1) * nx)), uf(sz(n * nu));
  std::copy(p.x0.begin(), p.x0.end(), xf.begin());
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < nu; ++i) uf[sz(k * nu + i)] = uni(-0.5, 0.5);
    for (int i = 0; i < nx; ++i) {
      double v = p.c[sz(k * nx + i)];
      for (int j = 0; j < nx; ++j) v += p.a(k, i, j) * xf[sz(k * nx + j)];
      for (int j = 0; j < nu; ++j) v += p.b(k, i, j) * uf[sz(k * nu + j)];
      xf[sz((k + 1) * nx + i)] = v;
    }
  }
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < nu; ++i) {
      const std::size_t at = p.u_at(k, i);
      p.lbu[at] = uf[at] - uni(0.05, 1.0);
      p.ubu[at] = uf[at] + uni(0.05, 1.0);
      p.mask_lbu[at] = enabled();
      p.mask_ubu[at] = enabled();
    }
  for (int k = 1; k <= n; ++k)
    for (int i = 0; i < p.nbx(); ++i) {
      const std::size_t at = p.bx_at(k, i);
      const double xv = xf[sz(k * nx + inst->idxbx[i])];
      p.lbx[at] = xv - uni(0.05, 1.0);
      p.ubx[at] = xv + uni(0.05, 1.0);
      p.mask_lbx[at] = enabled();
      p.mask_ubx[at] = enabled();
    }
  for (int k = 1; k <= n; ++k) {
    if (!p.has_g(k)) continue;
    for (int i = 0; i < p.ng(); ++i) {
      double dx = 0.0;
      for (int j = 0; j < p.ngc(); ++j) {
        p.dm(k, i, j) = N01(rng);
        dx += p.dm(k, i, j) * xf[sz(k * nx + j)];
      }
      const std::size_t at = p.g_at(k, i);
      p.d[at] = dx + uni(-0.5, 0.8);  // some rows violated at the feasible point: slack > 0
      p.zl[at] = uni(0.0, 2.0);
      p.Zl[at] = U01(rng) < opt.zero_l2_probability ? 0.0 : uni(0.1, 3.0);
      p.mask_g[at] = enabled();
    }
  }
  return p;
}

Solver::Solver(const qp_instance* inst)
    : inst_(inst), mem_(new std::max_align_t[inst->size / sizeof(std::max_align_t) + 1]) {
  inst_->init(mem_.get());
  inst_->view(mem_.get(), &view_);
}

void Solver::load(const Problem& p) {
  copy_to(p.x0, view_.x0);
  copy_to(p.A, view_.A);
  copy_to(p.B, view_.B);
  copy_to(p.c, view_.c);
  copy_to(p.Q, view_.Q);
  copy_to(p.S, view_.S);
  copy_to(p.R, view_.R);
  copy_to(p.q, view_.q);
  copy_to(p.r, view_.r);
  copy_to(p.lbu, view_.lbu);
  copy_to(p.ubu, view_.ubu);
  copy_to(p.lbx, view_.lbx);
  copy_to(p.ubx, view_.ubx);
  copy_to(p.D, view_.D);
  copy_to(p.d, view_.d);
  copy_to(p.zl, view_.zl);
  copy_to(p.Zl, view_.Zl);
  copy_to(p.mask_lbu, view_.mask_lbu);
  copy_to(p.mask_ubu, view_.mask_ubu);
  copy_to(p.mask_lbx, view_.mask_lbx);
  copy_to(p.mask_ubx, view_.mask_ubx);
  copy_to(p.mask_g, view_.mask_g);
}

int Solver::solve() {
  return inst_->solve(mem_.get());
}

Solution Solver::read() const {
  Solution s;
  const int nx = inst_->nx, nu = inst_->nu, n = inst_->n;
  const int ngs = inst_->g_last - inst_->g_first + 1;
  s.status = *view_.status;
  s.iter = *view_.iter;
  s.res_stat = *view_.res_stat;
  s.res_eq = *view_.res_eq;
  s.res_ineq = *view_.res_ineq;
  s.res_comp = *view_.res_comp;
  s.mu = *view_.mu;
  copy_from(view_.x, s.x, sz((n + 1) * nx));
  copy_from(view_.u, s.u, sz(n * nu));
  copy_from(view_.pi, s.pi, sz(n * nx));
  copy_from(view_.lam_lbu, s.lam_lbu, sz(n * nu));
  copy_from(view_.lam_ubu, s.lam_ubu, sz(n * nu));
  copy_from(view_.lam_lbx, s.lam_lbx, sz((n + 1) * inst_->nbx_a));
  copy_from(view_.lam_ubx, s.lam_ubx, sz((n + 1) * inst_->nbx_a));
  copy_from(view_.lam_g, s.lam_g, sz(ngs * inst_->ng_a));
  copy_from(view_.s, s.s, sz(ngs * inst_->ng_a));
  copy_from(view_.lam_s, s.lam_s, sz(ngs * inst_->ng_a));
  return s;
}

void Solver::write_solution(const Solution& s) {
  copy_to(s.x, view_.x);
  copy_to(s.u, view_.u);
  copy_to(s.pi, view_.pi);
  copy_to(s.lam_lbu, view_.lam_lbu);
  copy_to(s.lam_ubu, view_.lam_ubu);
  copy_to(s.lam_lbx, view_.lam_lbx);
  copy_to(s.lam_ubx, view_.lam_ubx);
  copy_to(s.lam_g, view_.lam_g);
  copy_to(s.s, view_.s);
  copy_to(s.lam_s, view_.lam_s);
}

}  // namespace loong::qp_test
