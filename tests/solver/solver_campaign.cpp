// Randomized failure campaign of the checked-in default solver (issue 16, item 5).
//
//   solver_campaign [--rti-steps N] [--qps M] [--seed S] [--quiet]
//
// Part 1: N RTI steps of a closed-loop circle (the solver's own discrete model as the plant)
// where most steps perturb the state, a stage parameter, a corridor or an option with NaN, Inf,
// huge finite values, non-unit tangents, contradictory rows or invalid tolerances / iteration
// limits. Part 2: M QPs of the same loop whose data (after a clean preparation) is perturbed
// inside the solver struct, as an overflowing stage function or a corrupted memory word would
// leave it: NaN, Inf, huge entries, indefinite Hessians, crossed bounds, negative slack weights.
//
// After every call: the status is one of LRTI_STATUS_*; every entry of s.x and s.u is finite;
// a failed step (nan-input, qp-failed, invalid-argument) leaves the plan bit for bit as it was
// before preparation (the kept plan). Counts per status and per perturbation are printed.
// Exit 0 only when no NaN, no contract violation occurred and every perturbation kind ran
// (a run that perturbed nothing proves nothing); a crash is a non-zero exit by itself.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "loong_default_solver.h"
#include "solver/circle_scenario.hpp"

namespace {

using Solver = loong_default_solver;
constexpr int kNx = LRTI_NX, kNu = LRTI_NU, kN = LRTI_N, kNp = LRTI_NP;
constexpr int kNg = LRTI_NG, kNgc = LRTI_NG_COLS;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRadius = 8.0, kHeight = 1.5, kTube = 1.0;

struct Counts {
  std::map<std::string, long> perturbation;  // kind -> steps it was applied in
  long status[6] = {0, 0, 0, 0, 0, 0};
  long bad_status = 0;    // a status outside LRTI_STATUS_*
  long nan_outputs = 0;   // steps after which s.x or s.u held a non-finite entry
  long plan_changed = 0;  // failed steps whose plan differs from the one before
  long huge_outputs = 0;  // finite plans with an entry above 1e6 (information only)
  long resets = 0;        // the loop went back to hover (drift or a poisoned plan)
  long steps = 0;
  std::map<int, long> qp_status;  // LQP status of the QP campaign's feedbacks
};

class Campaign {
 public:
  explicit Campaign(unsigned seed) : rng_(seed), s_(new Solver) { restart(); }

  void rti_step(Counts& c) {
    prepare_cycle();
    const double tol = s_->opts.qp_tol, acc = s_->opts.accept_tol, slk = s_->opts.slack_tol;
    const int max_iter = s_->opts.qp_max_iter, warm = s_->opts.qp_warm_start;
    std::vector<double> x0 = next_x0_;
    // About 30% clean steps, else one to three perturbations.
    if (uniform() > 0.3) {
      const int n = 1 + static_cast<int>(uniform() * 3.0);
      for (int i = 0; i < n; ++i) perturb_inputs(c, x0);
    }
    const std::vector<double> before = plan();
    (void)loong_default_preparation(s_.get());
    (void)loong_default_set_x0(s_.get(), x0.data());
    const int st = loong_default_feedback(s_.get());
    check(c, st, before);
    s_->opts.qp_tol = tol;
    s_->opts.accept_tol = acc;
    s_->opts.slack_tol = slk;
    s_->opts.qp_max_iter = max_iter;
    s_->opts.qp_warm_start = warm;
    advance(st);
  }

  void qp_step(Counts& c) {
    prepare_cycle();
    if (loong_default_preparation(s_.get()) != LRTI_STATUS_SOLVED) {
      restart();
      ++c.resets;
      return;
    }
    (void)loong_default_set_x0(s_.get(), next_x0_.data());
    const int n = 1 + static_cast<int>(uniform() * 3.0);
    for (int i = 0; i < n; ++i) perturb_qp(c);
    const std::vector<double> before = plan();
    const int st = loong_default_feedback(s_.get());
    ++c.qp_status[s_->stats.qp_status];
    check(c, st, before);
    advance(st);
  }

  int resets() const { return resets_; }

 private:
  double uniform() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_); }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  double sign() { return uniform() < 0.5 ? -1.0 : 1.0; }
  // A value no finite arithmetic handles well: NaN, +-Inf, or huge finite ones.
  double poison() {
    static const double values[] = {
        kNaN, kInf, -kInf, 1e300, -1e300, std::numeric_limits<double>::max(), 1e154, -1e154, 1e30};
    return values[pick(static_cast<int>(std::size(values)))];
  }
  double huge() {
    static const double values[] = {1e6,   1e12,  1e30,  1e100,
                                    1e154, 1e200, 1e300, std::numeric_limits<double>::max()};
    return sign() * values[pick(static_cast<int>(std::size(values)))];
  }

  void restart() {
    loong_default_init(s_.get());
    std::vector<double> x(kNx, 0.0);
    const double x_init[] = LRTI_X_INIT;
    std::copy(std::begin(x_init), std::end(x_init), x.begin());
    // Hover on the circle at theta = 0, facing along it.
    x[LRTI_IDX_P + 0] = kRadius;
    x[LRTI_IDX_P + 2] = kHeight;
    (void)loong_default_reset(s_.get(), x.data());
    next_x0_ = x;
    ++resets_;
  }

  // The clean inputs of one cycle: shift, the circle linearised at each stage's progress, a
  // box of half-width kTube around each corridor stage's path point.
  void prepare_cycle() {
    loong_default_shift(s_.get());
    for (int k = 0; k <= kN; ++k) {
      double p[kNp] = {0};
      const double th = s_->x[k][LRTI_IDX_THETA];
      p[LRTI_PAR_THETA_HAT] = th;
      loong::solver::circle_point(kRadius, kHeight, th, p + LRTI_PAR_PATH_POINT,
                                  p + LRTI_PAR_TANGENT);
      (void)loong_default_set_params(s_.get(), k, p);
    }
    for (int k = LRTI_G_FIRST; k <= LRTI_CORRIDOR_LAST; ++k) {
      double D[kNg * kNgc] = {0}, d[kNg] = {0};
      const double* c = s_->p[k] + LRTI_PAR_PATH_POINT;
      const int rows = std::min(6, kNg);
      for (int r = 0; r < rows; ++r) {
        const int axis = r / 2;
        const double sgn = r % 2 == 0 ? 1.0 : -1.0;
        D[r * kNgc + axis] = sgn;
        d[r] = sgn * c[axis] + kTube;
      }
      (void)loong_default_set_corridor(s_.get(), k, rows, D, d);
    }
  }

  void perturb_inputs(Counts& c, std::vector<double>& x0) {
    const int kind = pick(10);
    switch (kind) {
      case 0:
        x0[pick(kNx)] = uniform() < 0.5 ? kNaN : sign() * kInf;
        ++c.perturbation["state NaN/Inf"];
        break;
      case 1:
        x0[pick(kNx)] = huge();
        ++c.perturbation["state huge"];
        break;
      case 2:  // a plausible but wrong state: metres off, a non-unit quaternion
        for (int i = 0; i < kNx; ++i) x0[i] += (uniform() - 0.5) * (i < 3 ? 4.0 : 1.0);
        ++c.perturbation["state noise"];
        break;
      case 3: {
        double p[kNp];
        const int k = pick(kN + 1);
        std::memcpy(p, s_->p[k], sizeof p);
        p[pick(kNp)] = uniform() < 0.5 ? poison() : huge();
        (void)loong_default_set_params(s_.get(), k, p);
        ++c.perturbation["parameter NaN/Inf/huge"];
        break;
      }
      case 4: {
        double p[kNp];
        const int k = pick(kN + 1);
        std::memcpy(p, s_->p[k], sizeof p);
        const double scale = uniform() < 0.3 ? 0.0 : 0.5 + 2.0 * uniform();
        for (int i = 0; i < 3; ++i) p[LRTI_PAR_TANGENT + i] *= scale;
        (void)loong_default_set_params(s_.get(), k, p);
        ++c.perturbation["tangent zero/non-unit"];
        break;
      }
      case 5: {
        const int k = LRTI_G_FIRST + pick(LRTI_G_LAST - LRTI_G_FIRST + 1);
        double D[kNg * kNgc] = {0}, d[kNg] = {0};
        const int rows = 1 + pick(kNg);
        for (int i = 0; i < rows * kNgc; ++i) D[i] = uniform() - 0.5;
        for (int i = 0; i < rows; ++i) d[i] = uniform();
        if (uniform() < 0.5) {
          D[pick(rows * kNgc)] = poison();
        } else {
          d[pick(rows)] = poison();
        }
        (void)loong_default_set_corridor(s_.get(), k, rows, D, d);
        ++c.perturbation["corridor NaN/Inf/huge"];
        break;
      }
      case 6: {
        // Contradictory rows on every corridor stage: x <= a and x >= a + gap, or 0 <= -1.
        const int axis = pick(3);
        const double a = s_->x[1][LRTI_IDX_P + axis], gap = 0.5 + 10.0 * uniform();
        double D[kNg * kNgc] = {0}, d[kNg] = {0};
        D[axis] = 1.0;
        d[0] = a;
        D[kNgc + axis] = -1.0;
        d[1] = -(a + gap);
        d[2] = -1.0;  // row 2: D = 0, 0 <= -1
        for (int k = LRTI_G_FIRST; k <= LRTI_CORRIDOR_LAST; ++k)
          (void)loong_default_set_corridor(s_.get(), k, 3, D, d);
        ++c.perturbation["corridor contradictory"];
        break;
      }
      case 7: {
        static const double tols[] = {kNaN, 0.0, -1.0, kInf, 1e-300, 1e300};
        if (uniform() < 0.5) {
          s_->opts.qp_tol = tols[pick(6)];
        } else {
          s_->opts.accept_tol = tols[pick(6)];
        }
        s_->opts.slack_tol = uniform() < 0.2 ? kNaN : s_->opts.slack_tol;
        ++c.perturbation["option NaN/zero/negative tolerance"];
        break;
      }
      case 8: {
        static const int iters[] = {0, -1, 1, -1000000};
        s_->opts.qp_max_iter = iters[pick(4)];
        s_->opts.qp_warm_start = uniform() < 0.5 ? 7 : -1;
        ++c.perturbation["option zero/negative iteration limit"];
        break;
      }
      default: {
        // reset() to a state with a bad entry: a status, never a poisoned plan.
        std::vector<double> x = x0;
        x[pick(kNx)] = poison();
        const std::vector<double> before = plan();
        if (loong_default_reset(s_.get(), x.data()) != LRTI_STATUS_SOLVED && plan() != before) {
          ++c.plan_changed;
        }
        if (!finite_plan()) ++c.nan_outputs;
        ++c.perturbation["reset to a bad state"];
        prepare_cycle_params_only();
        break;
      }
    }
  }

  void prepare_cycle_params_only() {
    for (int k = 0; k <= kN; ++k) {
      double p[kNp] = {0};
      const double th = s_->x[k][LRTI_IDX_THETA];
      p[LRTI_PAR_THETA_HAT] = th;
      loong::solver::circle_point(kRadius, kHeight, th, p + LRTI_PAR_PATH_POINT,
                                  p + LRTI_PAR_TANGENT);
      (void)loong_default_set_params(s_.get(), k, p);
    }
  }

  void perturb_qp(Counts& c) {
    auto& q = s_->qp.data;
    const int k = pick(kN);
    const int kind = pick(9);
    switch (kind) {
      case 0:
        (pick(2) ? q.A[k][pick(kNx)][pick(kNx)] : q.B[k][pick(kNx)][pick(kNu)]) = poison();
        ++c.perturbation["QP dynamics NaN/Inf/huge"];
        break;
      case 1:
        q.c[k][pick(kNx)] = uniform() < 0.5 ? poison() : huge();
        ++c.perturbation["QP dynamics offset"];
        break;
      case 2: {
        const int i = pick(kNx);
        q.Q[k + 1][i][i] = uniform() < 0.5 ? -huge() * (1.0 + uniform()) : poison();
        ++c.perturbation["QP state Hessian indefinite/NaN"];
        break;
      }
      case 3: {
        const int i = pick(kNu);
        q.R[k][i][i] = uniform() < 0.5 ? -1e3 * uniform() : poison();
        ++c.perturbation["QP input Hessian indefinite/NaN"];
        break;
      }
      case 4:
        (pick(2) ? q.q[k + 1][pick(kNx)] : q.r[k][pick(kNu)]) = uniform() < 0.5 ? poison() : huge();
        ++c.perturbation["QP gradient NaN/huge"];
        break;
      case 5: {
        // Crossed (contradictory) enabled input bounds, or a NaN bound.
        const int i = pick(kNu);
        q.mask_lbu[k][i] = q.mask_ubu[k][i] = 1;
        q.lbu[k][i] = 1.0 + uniform();
        q.ubu[k][i] = uniform() < 0.7 ? -1.0 - uniform() : poison();
        ++c.perturbation["QP crossed/NaN input bounds"];
        break;
      }
      case 6: {
        const int i = pick(LQP_NBX_A);
        q.mask_lbx[k + 1][i] = q.mask_ubx[k + 1][i] = 1;
        q.lbx[k + 1][i] = 1.0 + uniform();
        q.ubx[k + 1][i] = uniform() < 0.7 ? -1.0 - uniform() : poison();
        ++c.perturbation["QP crossed/NaN state bounds"];
        break;
      }
      case 7: {
        const int g = pick(LRTI_G_LAST - LRTI_G_FIRST + 1), r = pick(kNg);
        q.mask_g[g][r] = 1;
        if (uniform() < 0.5) {
          q.D[g][r][pick(kNgc)] = poison();
        } else {
          q.d[g][r] = poison();
        }
        ++c.perturbation["QP soft row NaN/Inf/huge"];
        break;
      }
      default: {
        const int g = pick(LRTI_G_LAST - LRTI_G_FIRST + 1), r = pick(kNg);
        (pick(2) ? q.zl[g][r] : q.Zl[g][r]) = uniform() < 0.5 ? -1.0 - uniform() : poison();
        ++c.perturbation["QP slack weight negative/NaN"];
        break;
      }
    }
  }

  std::vector<double> plan() const {
    std::vector<double> v;
    v.reserve((kN + 1) * kNx + kN * kNu);
    for (int k = 0; k <= kN; ++k) v.insert(v.end(), s_->x[k], s_->x[k] + kNx);
    for (int k = 0; k < kN; ++k) v.insert(v.end(), s_->u[k], s_->u[k] + kNu);
    return v;
  }
  bool finite_plan() const {
    const std::vector<double> v = plan();
    return std::all_of(v.begin(), v.end(), [](double d) { return std::isfinite(d); });
  }

  void check(Counts& c, int st, const std::vector<double>& before) {
    ++c.steps;
    if (st < 0 || st > 5) {
      ++c.bad_status;
    } else {
      ++c.status[st];
    }
    const std::vector<double> after = plan();
    if (!std::all_of(after.begin(), after.end(), [](double d) { return std::isfinite(d); })) {
      ++c.nan_outputs;
    } else if (std::any_of(after.begin(), after.end(),
                           [](double d) { return std::fabs(d) > 1e6; })) {
      ++c.huge_outputs;
    }
    const bool failed = st == LRTI_STATUS_NAN_INPUT || st == LRTI_STATUS_QP_FAILED ||
                        st == LRTI_STATUS_INVALID_ARGUMENT;
    if (failed && std::memcmp(after.data(), before.data(), after.size() * sizeof(double)) != 0)
      ++c.plan_changed;
  }

  // The plant is the solver's own prediction (plus the campaign's perturbations): next state
  // x[1] of the plan. Back to hover when the plan left the plausible range, so the campaign keeps
  // exercising flight-like states, and every 500 cycles.
  void advance(int /*status*/) {
    next_x0_.assign(s_->x[1], s_->x[1] + kNx);
    bool far = ++since_restart_ >= 500;
    for (int i = 0; i < kNx && !far; ++i) far = !(std::fabs(next_x0_[i]) < 100.0);
    if (far) {
      restart();
      since_restart_ = 0;
    }
  }

  std::mt19937_64 rng_;
  std::unique_ptr<Solver> s_;
  std::vector<double> next_x0_;
  int resets_ = 0, since_restart_ = 0;
};

void print(const char* title, const Counts& c, int resets) {
  static const char* names[] = {"solved",    "max-iterations", "infeasible-softened",
                                "nan-input", "qp-failed",      "invalid-argument"};
  std::printf(
      "%s: %ld steps, %ld NaN outputs, %ld failed steps with a changed plan, %ld bad "
      "statuses, %ld crashes\n",
      title, c.steps, c.nan_outputs, c.plan_changed, c.bad_status, 0L);
  std::printf("  statuses:");
  for (int i = 0; i < 6; ++i) std::printf(" %s %ld", names[i], c.status[i]);
  std::printf("\n  finite plans with |entry| > 1e6: %ld; restarts from hover: %d\n", c.huge_outputs,
              resets);
  if (!c.qp_status.empty()) {
    std::printf("  QP statuses (LQP_STATUS_*):");
    for (const auto& [k, v] : c.qp_status) std::printf(" %d:%ld", k, v);
    std::printf("\n");
  }
  for (const auto& [k, v] : c.perturbation) std::printf("  %-40s %ld\n", k.c_str(), v);
}

long arg(int argc, char** argv, const char* name, long fallback) {
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], name) == 0) {
      char* end = nullptr;
      const long v = std::strtol(argv[i + 1], &end, 10);
      if (end == argv[i + 1] || *end != '\0' || v < 0 || v > 100000000) {
        std::fprintf(stderr, "solver_campaign: %s: expected an integer in 0..1e8, got '%s'\n", name,
                     argv[i + 1]);
        std::exit(2);
      }
      return v;
    }
  }
  return fallback;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; i += 2) {
    const std::string a = argv[i];
    if (a != "--rti-steps" && a != "--qps" && a != "--seed" && a != "--min-each") {
      std::fprintf(stderr,
                   "usage: solver_campaign [--rti-steps N] [--qps M] [--seed S] [--min-each K]\n");
      return 2;
    }
  }
  const long steps = arg(argc, argv, "--rti-steps", 10000);
  const long qps = arg(argc, argv, "--qps", 10000);
  const unsigned seed = static_cast<unsigned>(arg(argc, argv, "--seed", 1));
  // Each perturbation kind and the failure statuses must have occurred at least this often.
  const long min_each = arg(argc, argv, "--min-each", 1);

  Counts rti, qp;
  Campaign a(seed);
  for (long i = 0; i < steps; ++i) a.rti_step(rti);
  print("RTI steps", rti, a.resets());
  Campaign b(seed + 1000);
  for (long i = 0; i < qps; ++i) b.qp_step(qp);
  print("perturbed QPs", qp, b.resets());

  int rc = 0;
  for (const Counts* c : {&rti, &qp}) {
    if (c->nan_outputs != 0 || c->plan_changed != 0 || c->bad_status != 0) rc = 1;
  }
  if (steps > 0) {
    if (rti.perturbation.size() < 10 || rti.status[LRTI_STATUS_NAN_INPUT] < min_each ||
        rti.status[LRTI_STATUS_QP_FAILED] < min_each ||
        rti.status[LRTI_STATUS_INVALID_ARGUMENT] < min_each) {
      std::printf("FAIL: the RTI campaign did not exercise every perturbation and failure\n");
      rc = 1;
    }
    for (const auto& [k, v] : rti.perturbation)
      if (v < min_each) rc = 1;
  }
  if (qps > 0) {
    if (qp.perturbation.size() < 9 || qp.status[LRTI_STATUS_QP_FAILED] < min_each) {
      std::printf("FAIL: the QP campaign did not exercise every perturbation and a QP failure\n");
      rc = 1;
    }
    for (const auto& [k, v] : qp.perturbation)
      if (v < min_each) rc = 1;
  }
  std::printf("%s\n", rc == 0 ? "campaign: PASS" : "campaign: FAIL");
  return rc;
}
