// bench_qp_replay DIR [--repeats R] [--json OUT] [--verbose]: solves every recorded QP of DIR
// (runtime/solver/qp_record.hpp; `loong bench --airframe F --record DIR`, or LOONG_QP_RECORD=DIR
// on any run) with the QP template at the default airframe's dimensions (replay_qp_default.c),
// twice each: cold (opts.warm_start = 0) and as the loop solved it (from the recorded warm-start
// point when the loop warm-started, else cold), at the loop's tolerances and iteration cap.
// Reports median / p99 of iterations and thread CPU time (the per-QP minimum over R repeats),
// the QPs not solved (status != SOLVED) and the QPs the RTI loop would reject (not solved, and
// not at the iteration cap with dynamics and inequality residuals below accept_tol = 1e-4).
#include <fmt/core.h>
#include <time.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>
#include <vector>

#include "solver/qp_record.hpp"

extern "C" {
#include "loong_default_config.h"
}
#undef LQP_FN
#define LQP_FN(name) replay_qp_##name
#include "ocp_qp.h"

// A baseline template may predate stats.fixed_bound_violation.
#ifdef LOONG_REPLAY_NO_FIXED_BOUND
#define LOONG_REPLAY_FIXED_BOUND(qp) -1.0
#else
#define LOONG_REPLAY_FIXED_BOUND(qp) (qp).stats.fixed_bound_violation
#endif

namespace {

using loong::solver::RecordedQp;
using Qp = replay_qp_solver;

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

loong::solver::QpDims instance_dims() {
  loong::solver::QpDims m;
  m.nx = LQP_NX;
  m.nu = LQP_NU;
  m.n = LQP_N;
  m.nbx = LQP_NBX;
  m.nbx_a = LQP_NBX_A;
  m.ng = LQP_NG;
  m.ng_a = LQP_NG_A;
  m.ngc = LQP_NG_COLS;
  m.ngc_a = LQP_NGC_A;
  m.g_first = LQP_G_FIRST;
  m.g_last = LQP_G_LAST;
#ifdef LQP_NGEN_A
  m.ngen = LQP_NGEN;
  m.ngen_a = LQP_NGEN_A;
#endif
  const int idx[LQP_NBX_A] = LQP_IDXBX;
  m.idxbx.assign(idx, idx + LQP_NBX_A);
  return m;
}

template <class A>
void put_flat(A& dst, const std::vector<typename std::remove_all_extents_t<A>>& v) {
  std::memcpy(&dst, v.data(), sizeof(dst));
}

void load(Qp& qp, const RecordedQp& r, bool warm) {
  auto& d = qp.data;
  put_flat(d.x0, r.x0);
  put_flat(d.A, r.A);
  put_flat(d.B, r.B);
  put_flat(d.c, r.c);
  put_flat(d.Q, r.Q);
  put_flat(d.S, r.S);
  put_flat(d.R, r.R);
  put_flat(d.q, r.q);
  put_flat(d.r, r.r);
  put_flat(d.lbu, r.lbu);
  put_flat(d.ubu, r.ubu);
  put_flat(d.lbx, r.lbx);
  put_flat(d.ubx, r.ubx);
  put_flat(d.D, r.D);
  put_flat(d.d, r.d);
  put_flat(d.zl, r.zl);
  put_flat(d.Zl, r.Zl);
  put_flat(d.mask_lbu, r.mask_lbu);
  put_flat(d.mask_ubu, r.mask_ubu);
  put_flat(d.mask_lbx, r.mask_lbx);
  put_flat(d.mask_ubx, r.mask_ubx);
  put_flat(d.mask_g, r.mask_g);
#ifdef LQP_NGEN_A /* a baseline template may predate the general rows */
  put_flat(d.Cg, r.Cg);
  put_flat(d.Dg, r.Dg);
  put_flat(d.lg, r.lg);
  put_flat(d.ug, r.ug);
  put_flat(d.zl_gen, r.zl_gen);
  put_flat(d.Zl_gen, r.Zl_gen);
  put_flat(d.mask_lg, r.mask_lg);
  put_flat(d.mask_ug, r.mask_ug);
  put_flat(d.soft_gen, r.soft_gen);
  put_flat(qp.sol.lam_lg, r.lam_lg);
  put_flat(qp.sol.lam_ug, r.lam_ug);
  put_flat(qp.sol.sl, r.sl);
  put_flat(qp.sol.su, r.su);
  put_flat(qp.sol.lam_sl, r.lam_sl);
  put_flat(qp.sol.lam_su, r.lam_su);
#endif
  auto& s = qp.sol;
  put_flat(s.x, r.x);
  put_flat(s.u, r.u);
  put_flat(s.pi, r.pi);
  put_flat(s.lam_lbu, r.lam_lbu);
  put_flat(s.lam_ubu, r.lam_ubu);
  put_flat(s.lam_lbx, r.lam_lbx);
  put_flat(s.lam_ubx, r.lam_ubx);
  put_flat(s.lam_g, r.lam_g);
  put_flat(s.s, r.s);
  put_flat(s.lam_s, r.lam_s);
  replay_qp_default_options(&qp.opts);
  qp.opts.max_iter = r.max_iter;
  qp.opts.tol_stat = r.tol_stat;
  qp.opts.tol_eq = r.tol_eq;
  qp.opts.tol_ineq = r.tol_ineq;
  qp.opts.tol_comp = r.tol_comp;
  qp.opts.tol_scaled = 0;
  qp.opts.warm_start = warm && r.warm ? 1 : 0;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5));
  return v[i];
}

struct ModeResult {
  std::vector<double> iters, ms;
  int not_solved = 0, rejected = 0, max_iter = 0;
  std::map<int, int> by_status;
  std::vector<std::string> failed_files;
};

}  // namespace

constexpr const char* kUsage =
    "usage: bench_qp_replay DIR [--repeats R] [--json OUT] [--verbose]\n";

int main(int argc, char** argv) {
  std::string dir, json;
  int repeats = 3;
  bool verbose = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      fmt::print("{}", kUsage);
      return 0;
    } else if (a == "--verbose") {
      verbose = true;
    } else if (a == "--repeats" && i + 1 < argc) {
      const std::string v = argv[++i];
      char* end = nullptr;
      const long r = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || r < 1 || r > 1000) {
        fmt::print(stderr, "--repeats: '{}' is not an integer in [1, 1000]\n", v);
        return 1;
      }
      repeats = static_cast<int>(r);
    } else if (a == "--json" && i + 1 < argc) {
      json = argv[++i];
    } else if (dir.empty() && !a.starts_with("-")) {
      dir = a;
    } else {
      fmt::print(stderr, "unexpected argument '{}'\n{}", a, kUsage);
      return 1;
    }
  }
  if (dir.empty()) {
    fmt::print(stderr, "{}", kUsage);
    return 1;
  }
  std::vector<RecordedQp> qps;
  std::vector<std::filesystem::path> files;
  const loong::solver::QpDims dims = instance_dims();
  try {  // a missing folder or a malformed file: one message naming it, no crash
    files = loong::solver::list_qp_records(dir);
    for (const auto& f : files) {
      qps.push_back(loong::solver::read_qp_record(f));
      if (!(qps.back().dims == dims)) {
        fmt::print(stderr, "{}: QP dimensions differ from the default airframe's instance\n",
                   f.string());
        return 1;
      }
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}: {}\n", dir, e.what());
    return 1;
  }
  if (qps.empty()) {
    fmt::print(stderr, "{}: no .lqp files\n", dir);
    return 1;
  }
  std::unique_ptr<Qp, void (*)(void*)> mem(
      static_cast<Qp*>(std::aligned_alloc(64, (sizeof(Qp) + 63) / 64 * 64)), std::free);
  Qp& qp = *mem;
  replay_qp_init(&qp);
  ModeResult res[2];  // 0 cold, 1 as in the loop
  int warm_count = 0;
  for (const auto& r : qps) warm_count += r.warm ? 1 : 0;
  for (int mode = 0; mode < 2; ++mode) {
    ModeResult& m = res[mode];
    m.ms.assign(qps.size(), 1e300);
    for (int rep = 0; rep < repeats; ++rep) {
      for (std::size_t i = 0; i < qps.size(); ++i) {
        load(qp, qps[i], mode == 1);
        const double t0 = thread_cpu_seconds();
        const int st = replay_qp_solve(&qp);
        const double t1 = thread_cpu_seconds();
        m.ms[i] = std::min(m.ms[i], 1e3 * (t1 - t0));
        if (rep > 0) continue;
        if (verbose && mode == 0) {
          // Stage-1 state bounds on components u_0 cannot move (row of B_0 zero): constant.
          const RecordedQp& r = qps[i];
          const int nx = r.dims.nx, nu = r.dims.nu;
          for (int b = 0; b < r.dims.nbx; ++b) {
            const int ix = r.dims.idxbx[b];
            bool actuated = false;
            for (int j = 0; j < nu; ++j) actuated = actuated || r.B[ix * nu + j] != 0.0;
            if (actuated) continue;
            double v = r.c[ix];
            for (int j = 0; j < nx; ++j) v += r.A[ix * nx + j] * r.x0[j];
            const std::size_t at = static_cast<std::size_t>(1 * r.dims.nbx_a + b);
            const double lo = r.mask_lbx[at] ? v - r.lbx[at] : 1e300;
            const double hi = r.mask_ubx[at] ? r.ubx[at] - v : 1e300;
            if (lo < 1e-6 || hi < 1e-6)
              fmt::print("  stage-1 bound x[{}] fixed at {:.6g}: margin lo {:.3g} hi {:.3g}\n", ix,
                         v, lo, hi);
          }
        }
        if (verbose) {
          fmt::print(
              "{} {}: status {} (loop {}), {} iterations (loop {}), res {:.1e} {:.1e} "
              "{:.1e} {:.1e} (tol {:.1e} {:.1e}), constant-bound violation {:.2g}\n",
              mode == 0 ? "cold" : "loop", files[i].filename().string(), st, qps[i].recorded_status,
              qp.stats.iter, qps[i].recorded_iter, qp.stats.res_stat, qp.stats.res_eq,
              qp.stats.res_ineq, qp.stats.res_comp, qps[i].tol_stat, qps[i].tol_comp,
              LOONG_REPLAY_FIXED_BOUND(qp));
        }
        m.iters.push_back(qp.stats.iter);
        ++m.by_status[st];
        if (st != LQP_STATUS_SOLVED) {
          ++m.not_solved;
          if (m.failed_files.size() < 20) m.failed_files.push_back(files[i].filename().string());
        }
        if (st == LQP_STATUS_MAX_ITER) ++m.max_iter;
        const bool accepted =
            st == LQP_STATUS_SOLVED ||
            (st == LQP_STATUS_MAX_ITER && qp.stats.res_eq <= 1e-4 && qp.stats.res_ineq <= 1e-4);
        if (!accepted) ++m.rejected;
      }
    }
  }
  nlohmann::json j = {{"dir", dir},
                      {"qps", qps.size()},
                      {"warm_in_loop", warm_count},
                      {"repeats", repeats},
                      {"clock", "thread CPU time, per-QP minimum over the repeats"}};
  const char* names[2] = {"cold", "loop"};
  fmt::print("{} QPs from {} ({} warm-started in the loop), {} repeats\n", qps.size(), dir,
             warm_count, repeats);
  fmt::print("mode   it. median  p99   max   ms median   p99     not solved  at cap  rejected\n");
  for (int mode = 0; mode < 2; ++mode) {
    const ModeResult& m = res[mode];
    const double itmax = *std::max_element(m.iters.begin(), m.iters.end());
    fmt::print("{:<6} {:9.0f} {:5.0f} {:5.0f} {:10.3f} {:7.3f} {:11d} {:7d} {:9d}\n", names[mode],
               quantile(m.iters, 0.5), quantile(m.iters, 0.99), itmax, quantile(m.ms, 0.5),
               quantile(m.ms, 0.99), m.not_solved, m.max_iter, m.rejected);
    nlohmann::json s;
    for (const auto& [st, n] : m.by_status) s[std::to_string(st)] = n;
    double mean = 0.0;
    for (double v : m.iters) mean += v / static_cast<double>(m.iters.size());
    j[names[mode]] = {{"iterations_median", quantile(m.iters, 0.5)},
                      {"iterations_p99", quantile(m.iters, 0.99)},
                      {"iterations_mean", mean},
                      {"iterations_max", itmax},
                      {"ms_median", quantile(m.ms, 0.5)},
                      {"ms_p99", quantile(m.ms, 0.99)},
                      {"not_solved", m.not_solved},
                      {"at_iteration_cap", m.max_iter},
                      {"rejected_by_rti", m.rejected},
                      {"by_status", s},
                      {"not_solved_files", m.failed_files}};
    if (!m.failed_files.empty()) {
      fmt::print("  {} not solved:", names[mode]);
      for (const auto& f : m.failed_files) fmt::print(" {}", f);
      fmt::print("\n");
    }
  }
  if (!json.empty()) {
    std::ofstream out(json);
    out << j.dump(2) << "\n";
  }
  return 0;
}
