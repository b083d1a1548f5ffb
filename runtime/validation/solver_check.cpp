#include "validation/solver_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "models/quadrotor.hpp"
#include "solver/mpcc_solver.hpp"
#include "validation/mpcc_nlp.hpp"
#include "validation/qp_kkt_check.hpp"

namespace loong::validation {
namespace {

struct SqpRun {
  bool ok = false;
  std::string failure;
  Eigen::MatrixXd x, u;
  std::vector<Eigen::VectorXd> slack;
  double reported_cost = 0.0;
  int sqp_iter = 0;
  std::vector<QpKktCheck> qps;  // first linearisation, and at the converged point
  // General rows of the QP at the converged point with a multiplier above 1e-6 (lam_lg or
  // lam_ug), the largest multiplier, and per row of the description how many stages.
  int general_active = 0;
  double general_max_multiplier = 0.0;
  std::vector<int> general_active_per_row;
};

// Counts the active general rows of the view's solution (multiplier above 1e-6).
void count_general(const lrti_qp_view& v, SqpRun& r) {
  r.general_active = 0;
  r.general_max_multiplier = 0.0;
  r.general_active_per_row.assign(static_cast<std::size_t>(std::max(0, v.ngen)), 0);
  for (int k = 0; k <= v.n; ++k)
    for (int i = 0; i < v.ngen; ++i) {
      const int e = k * v.ngen_a + i;
      const double lam =
          std::max(v.mask_lg[e] ? v.lam_lg[e] : 0.0, v.mask_ug[e] ? v.lam_ug[e] : 0.0);
      r.general_max_multiplier = std::max(r.general_max_multiplier, lam);
      if (lam > 1e-6) {
        ++r.general_active;
        ++r.general_active_per_row[static_cast<std::size_t>(i)];
      }
    }
}

std::string dimension_mismatch(const loong_solver_interface& i, const ocp::OcpProblem& pb) {
  const ocp::SoftRows& sr = pb.soft_rows;
  if (i.nx != pb.nx() || i.nu != pb.nu() || i.n != pb.horizon || i.np != pb.np()) {
    return fmt::format("generated solver has nx {} nu {} N {} np {}, the airframe {} {} {} {}",
                       i.nx, i.nu, i.n, i.np, pb.nx(), pb.nu(), pb.horizon, pb.np());
  }
  if (i.ng != sr.rows || (sr.rows > 0 && (i.g_first != sr.first_stage ||
                                          i.g_last != sr.last_stage || i.ng_cols != sr.cols))) {
    return fmt::format(
        "generated solver has {} corridor rows on stages {}..{}, the airframe {} "
        "on {}..{}",
        i.ng, i.g_first, i.g_last, sr.rows, sr.first_stage, sr.last_stage);
  }
  if (std::abs(i.dt - pb.dt) > 1e-15) return fmt::format("dt {} vs {}", i.dt, pb.dt);
  return {};
}

lrti_qp_view view_of(const solver::MpccSolver& s) {
  lrti_qp_view view{};
  s.iface().qp_view(const_cast<solver::MpccSolver&>(s).raw(), &view);
  return view;
}

QpKktCheck qp_of(const solver::MpccSolver& s) {
  return check_qp(view_of(s));
}

SqpRun run_sqp(solver::MpccSolver& s, const MpccCase& c, const ocp::OcpProblem& pb,
               const ValidateOptions& o) {
  const int max_iter = o.sqp_max_iter;
  SqpRun r;
  s.init();
  lrti_options& opts = s.options();
  opts.qp_tol = o.sqp_qp_tol;
  opts.qp_max_iter = 200;
  opts.kkt_tol = o.sqp_kkt_tol;
  opts.qp_warm_start = 1;
  opts.exact_hessian = o.sqp_exact_hessian ? 1 : 0;
  opts.qp_tol_absolute = o.sqp_qp_tol_absolute ? 1 : 0;
  opts.qp_polish = o.sqp_qp_polish ? 1 : 0;
  std::vector<double> x0(c.x0.data(), c.x0.data() + c.x0.size());
  auto fail = [&](const std::string& what, solver::SolverStatus st) {
    r.failure = fmt::format("{}: {}", what, solver::to_string(st));
    return r;
  };
  if (auto st = s.reset(x0); st != solver::SolverStatus::kSolved) return fail("reset", st);
  for (int k = 0; k <= pb.horizon; ++k) {
    const Eigen::VectorXd p = c.params.col(k);
    if (auto st = s.set_params(k, std::vector<double>(p.data(), p.data() + p.size()));
        st != solver::SolverStatus::kSolved) {
      return fail("set_params", st);
    }
  }
  s.clear_corridor();
  for (std::size_t i = 0; i < c.D.size(); ++i) {
    const int k = pb.soft_rows.first_stage + static_cast<int>(i);
    if (auto st = s.set_corridor(k, c.D[i], c.d[i]); st != solver::SolverStatus::kSolved) {
      return fail("set_corridor", st);
    }
  }
  if (auto st = s.set_x0(x0); st != solver::SolverStatus::kSolved) return fail("set_x0", st);
  // The first QP: the real linearisation at the cold start.
  if (auto st = s.preparation(); st != solver::SolverStatus::kSolved) {
    return fail("preparation", st);
  }
  const solver::SolverStatus first = s.feedback();
  if (first != solver::SolverStatus::kSolved && first != solver::SolverStatus::kSoftened) {
    return fail("first feedback", first);
  }
  r.qps.push_back(qp_of(s));
  // LOONG_VALIDATE_TRACE=1: one SQP iteration per solve() call, each iteration's statistics on
  // stderr (a diagnostic; the iterates are those of solve(max_iter) up to its stopping test).
  solver::SolverStatus st = solver::SolverStatus::kMaxIter;
  if (std::getenv("LOONG_VALIDATE_TRACE") != nullptr) {
    int total = 0;
    for (int it = 0; it < max_iter; ++it) {
      st = s.solve(1);
      const lrti_stats& q = s.stats();
      total += q.sqp_iter;
      std::fprintf(stderr,
                   "trace %s it %d: status %d qp %d (%d it) polished %d hess_reg %.2g step %.2e "
                   "kkt stat %.2e eq %.2e ineq %.2e comp %.2e cost %.12g\n",
                   c.name.c_str(), it, static_cast<int>(st), q.qp_status, q.qp_iter, q.qp_polished,
                   q.hess_reg, q.step_inf, q.kkt_stat, q.kkt_eq, q.kkt_ineq, q.kkt_comp, q.cost);
      if (st != solver::SolverStatus::kMaxIter) break;  // converged (or failed)
    }
    r.sqp_iter = total;
    const lrti_qp_view v = view_of(s);
    for (int k = 0; k <= v.n; ++k)
      for (int i = 0; i < v.ngen; ++i) {
        const int e = k * v.ngen_a + i;
        if (!(v.mask_lg[e] || v.mask_ug[e])) continue;
        if (v.lam_lg[e] == 0.0 && v.lam_ug[e] == 0.0 && v.sl[e] == 0.0 && v.su[e] == 0.0) continue;
        std::fprintf(stderr,
                     "trace %s general k %d row %d: lg %.3e ug %.3e sl %.3e su %.3e lam_lg %.6e "
                     "lam_ug %.6e lam_sl %.3e lam_su %.3e\n",
                     c.name.c_str(), k, i, v.lg[e], v.ug[e], v.sl[e], v.su[e], v.lam_lg[e],
                     v.lam_ug[e], v.lam_sl[e], v.lam_su[e]);
      }
  } else {
    st = s.solve(max_iter);
    r.sqp_iter = s.stats().sqp_iter;
  }
  if (st != solver::SolverStatus::kSolved && st != solver::SolverStatus::kSoftened) {
    return fail(fmt::format("solve after {} SQP iterations (KKT stat {:.1e}, eq {:.1e}, ineq "
                            "{:.1e}, comp {:.1e})",
                            r.sqp_iter, s.stats().kkt_stat, s.stats().kkt_eq, s.stats().kkt_ineq,
                            s.stats().kkt_comp),
                st);
  }
  r.reported_cost = s.stats().cost;
  r.x.resize(pb.nx(), pb.horizon + 1);
  r.u.resize(pb.nu(), pb.horizon);
  for (int k = 0; k <= pb.horizon; ++k) {
    r.x.col(k) = Eigen::Map<const Eigen::VectorXd>(s.x(k).data(), pb.nx());
  }
  for (int k = 0; k < pb.horizon; ++k) {
    r.u.col(k) = Eigen::Map<const Eigen::VectorXd>(s.u(k).data(), pb.nu());
  }
  for (std::size_t i = 0; i < c.D.size(); ++i) {
    const auto sl = s.slack(pb.soft_rows.first_stage + static_cast<int>(i));
    r.slack.push_back(Eigen::Map<const Eigen::VectorXd>(sl.data(), c.D[i].rows()));
  }
  // One more QP at the converged point: the linearisation with the optimum's active set.
  if (s.preparation() == solver::SolverStatus::kSolved) {
    const solver::SolverStatus last = s.feedback();
    if (last == solver::SolverStatus::kSolved || last == solver::SolverStatus::kSoftened) {
      r.qps.push_back(qp_of(s));
      count_general(view_of(s), r);
    }
  }
  r.ok = true;
  return r;
}

std::vector<double> row(const Eigen::MatrixXd& m, int r) {
  std::vector<double> v(static_cast<std::size_t>(m.cols()));
  for (Eigen::Index c = 0; c < m.cols(); ++c) v[static_cast<std::size_t>(c)] = m(r, c);
  return v;
}

}  // namespace

void solver_checks(const airframe::Airframe& af, const ReferenceCode& ref,
                   const CompiledCode& under, const std::vector<MpccCase>& cases,
                   const ValidateOptions& o, ValidationResult& res) {
  Report& r = res.report;
  const ocp::OcpProblem& pb = ref.mpcc.problem;
  const std::string name = af.params.name;
  const Tolerances& t = o.tol;

  std::vector<MpccNlpSolution> ipopt;
  int failed = 0;
  std::string failures;
  nlohmann::json per_case = nlohmann::json::object();
  for (const MpccCase& c : cases) {
    ipopt.push_back(solve_mpcc_nlp(ref, c, o.ipopt));
    const MpccNlpSolution& ip = ipopt.back();
    per_case[c.name] = {{"status", ip.status_text},
                        {"iterations", ip.iterations},
                        {"cost", ip.cost},
                        {"max_slack", ip.max_slack},
                        {"refined_on_active_set", ip.refined}};
    res.notes.push_back(
        fmt::format("Ipopt on `{}` ({}): {} in {} iterations, cost {:.10g}, max "
                    "slack {:.3g}",
                    c.name, c.description, ip.status_text, ip.iterations, ip.cost, ip.max_slack));
    if (!ip.ok) {
      ++failed;
      failures += c.name + ": " + ip.status_text + "; ";
    }
  }
  Check& ck =
      r.add("nlp.ipopt_failures", failed, 0.0, true,
            failed == 0 ? fmt::format("Ipopt solved all {} cases", cases.size()) : failures);
  ck.extra = per_case;

  auto fail_all = [&](const std::string& why) {
    r.add_failure("nlp.max_abs_diff_x", t.nlp_x, true, why);
    r.add_failure("nlp.max_abs_diff_u", t.nlp_u, true, why);
    r.add_failure("nlp.rel_cost_gap", t.nlp_rel_cost, true, why);
    r.add_failure("qp.max_kkt_residual", t.qp_kkt, true, why);
    r.add_failure("qp.max_solution_diff", t.qp_solution, true, why);
  };
  if (!under.has(name + "_interface")) {
    fail_all("the generated folder has no " + name + "_interface (no SQP solver)");
    return;
  }
  using InterfaceFn = const loong_solver_interface* (*)();
  const loong_solver_interface* iface =
      reinterpret_cast<InterfaceFn>(under.symbol(name + "_interface"))();
  if (iface == nullptr || iface->abi_version != LOONG_SOLVER_ABI_VERSION) {
    fail_all(fmt::format("{}_interface: ABI version {} (expected {})", name,
                         iface ? iface->abi_version : -1, LOONG_SOLVER_ABI_VERSION));
    return;
  }
  if (const std::string why = dimension_mismatch(*iface, pb); !why.empty()) {
    fail_all(why);
    return;
  }
  solver::MpccSolver sqp(iface);  // `under` keeps the code loaded
  const int nc = static_cast<int>(pb.constraints.size());
  if (const lrti_qp_view v = view_of(sqp); v.ngen != nc) {
    fail_all(
        fmt::format("the generated solver's QP has {} general rows per stage, the airframe's "
                    "description {}",
                    v.ngen, nc));
    return;
  }

  double dx = 0.0, du = 0.0, gap = 0.0, kkt = 0.0, qp_diff = 0.0, qp_diff_converged = 0.0;
  std::string nlp_failures, qp_failures;
  nlohmann::json nlp_cases = nlohmann::json::object(), qp_cases = nlohmann::json::object();
  nlohmann::json general_cases = nlohmann::json::object();
  int general_active_total = 0;
  std::string general_detail;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const MpccCase& c = cases[i];
    const SqpRun run = run_sqp(sqp, c, pb, o);
    if (!run.ok) {
      nlp_failures += c.name + ": generated SQP " + run.failure + "; ";
      if (!run.qps.empty() && run.qps.front().ok) {  // the first QP was solved and checkable
        kkt = std::max(kkt, run.qps.front().max_residual());
        qp_diff = std::max(qp_diff, run.qps.front().max_solution_diff);
      } else {
        qp_failures += c.name + ": " + run.failure + "; ";
      }
      continue;
    }
    const MpccNlpSolution& ip = ipopt[i];
    if (!ip.ok) {
      nlp_failures += c.name + ": Ipopt " + ip.status_text + "; ";
      continue;
    }
    Eigen::Index ur = 0, uc = 0, xr = 0, xc = 0;
    const double cx = (run.x - ip.x).cwiseAbs().maxCoeff(&xr, &xc);
    const double cu = (run.u - ip.u).cwiseAbs().maxCoeff(&ur, &uc);
    const auto& st = sqp.stats();
    nlohmann::json where = {{"u_at", {ur, uc}},        {"x_at", {xr, xc}},
                            {"sqp_u", run.u(ur, uc)},  {"ipopt_u", ip.u(ur, uc)},
                            {"kkt_stat", st.kkt_stat}, {"kkt_comp", st.kkt_comp},
                            {"kkt_eq", st.kkt_eq}};
    const double at_sqp = mpcc_objective(ref, c, run.x, run.u, run.slack);
    const double scale = std::max(1.0, std::abs(ip.cost));
    const double gap_reported = std::abs(run.reported_cost - ip.cost) / scale;
    const double gap_reference = std::abs(at_sqp - ip.cost) / scale;
    const double cgap = std::max(gap_reported, gap_reference);
    dx = std::max(dx, cx);
    du = std::max(du, cu);
    gap = std::max(gap, cgap);
    int ip_active = 0;
    std::vector<int> ip_per_row(static_cast<std::size_t>(nc), 0);
    double ip_max_slack = 0.0;
    for (const GeneralRowState& g : ip.general) {
      if (!g.active) continue;
      ++ip_active;
      ++ip_per_row[static_cast<std::size_t>(g.row)];
      ip_max_slack = std::max(ip_max_slack, g.slack);
    }
    if (nc > 0) {
      std::string rows;
      for (int i = 0; i < nc; ++i)
        if (ip_per_row[static_cast<std::size_t>(i)] > 0)
          rows += fmt::format("{}{} on {} stage(s)", rows.empty() ? "" : ", ",
                              pb.constraints[static_cast<std::size_t>(i)].name,
                              ip_per_row[static_cast<std::size_t>(i)]);
      general_cases[c.name] = {{"active_ipopt", ip_active},
                               {"active_sqp", run.general_active},
                               {"max_multiplier_ipopt", ip.general_max_multiplier},
                               {"max_multiplier_sqp", run.general_max_multiplier},
                               {"max_slack_ipopt", ip.general_max_slack},
                               {"rows", rows}};
      general_active_total += ip_active;
      if (ip_active > 0)
        general_detail += fmt::format("{}{}: {}", general_detail.empty() ? "" : "; ", c.name, rows);
    }
    nlp_cases[c.name] = {{"max_abs_diff_x", cx},
                         {"max_abs_diff_u", cu},
                         {"rel_cost_gap", cgap},
                         {"sqp_iterations", run.sqp_iter},
                         {"rel_cost_gap_reported", gap_reported},
                         {"rel_cost_gap_reference_objective", gap_reference},
                         {"sqp_cost", run.reported_cost},
                         {"ipopt_cost", ip.cost},
                         {"where", where}};
    for (std::size_t q = 0; q < run.qps.size(); ++q) {
      const QpKktCheck& qc = run.qps[q];
      const std::string label = c.name + (q == 0 ? "/first" : "/converged");
      if (!qc.ok) {
        qp_failures += label + ": " + qc.failure + "; ";
        continue;
      }
      kkt = std::max(kkt, qc.max_residual());
      double& diff = q == 0 ? qp_diff : qp_diff_converged;
      diff = std::max(diff, qc.max_solution_diff);
      qp_cases[label] = {{"stat", qc.stat},
                         {"dyn", qc.dyn},
                         {"primal", qc.primal},
                         {"dual", qc.dual},
                         {"comp", qc.comp},
                         {"solution_diff", qc.max_solution_diff},
                         {"active", qc.n_active},
                         {"dependent", qc.n_dependent},
                         {"kkt_dimension", qc.dimension}};
    }

    PlotSeries p;
    p.file = "nlp_" + c.name + ".svg";
    p.title = fmt::format("{}: '{}', generated SQP vs Ipopt", name, c.name);
    p.x_label = "stage k";
    p.y_label = "position [m], progress speed [m/s]";
    const models::StateLayout L(af.params.n_rotors());
    std::vector<double> ks(static_cast<std::size_t>(pb.horizon + 1));
    for (int k = 0; k <= pb.horizon; ++k) ks[static_cast<std::size_t>(k)] = k;
    const std::pair<int, const char*> rows[] = {
        {L.p, "p_x"}, {L.p + 1, "p_y"}, {L.p + 2, "p_z"}, {L.v_theta, "v_theta"}};
    for (const auto& [idx, label] : rows) {
      p.names.push_back(fmt::format("Ipopt {}", label));
      p.y.push_back(row(ip.x, idx));
      p.names.push_back(fmt::format("SQP {}", label));
      p.y.push_back(row(run.x, idx));
    }
    p.x.assign(p.y.size(), ks);
    res.plots.push_back(std::move(p));
  }
  // The value is over the cases that could be compared; any case that could not fails the check
  // and is named (with the solver's status text) in the detail.
  auto add = [&](const std::string& key, double v, double tol, const std::string& detail,
                 const std::string& failures, const nlohmann::json& extra) {
    Check& c = r.add(key, v, tol, true, failures.empty() ? detail : failures + detail);
    if (!failures.empty()) c.pass = false;
    c.extra = extra;
  };
  const std::string over = fmt::format("over {} MPCC cases", cases.size());
  add("nlp.max_abs_diff_x", dx, t.nlp_x, "generated SQP vs Ipopt, states " + over, nlp_failures,
      nlp_cases);
  add("nlp.max_abs_diff_u", du, t.nlp_u, "generated SQP vs Ipopt, inputs " + over, nlp_failures,
      nlp_cases);
  add("nlp.rel_cost_gap", gap, t.nlp_rel_cost,
      "|cost - cost_Ipopt| / max(1, |cost_Ipopt|), SQP's reported cost and the reference's at "
      "the SQP point",
      nlp_failures, nlp_cases);
  add("qp.max_kkt_residual", kkt, t.qp_kkt,
      "stationarity and complementarity relative to max(1, |gradient|_inf), dynamics and "
      "feasibility absolute, of the generated QP's solution, first and converged linearisation "
      "of every case",
      qp_failures, qp_cases);
  add("qp.max_solution_diff", qp_diff, t.qp_solution,
      "generated QP vs UMFPACK fixed-active-set KKT solve (relative primal difference), first "
      "linearisation of every case",
      qp_failures, qp_cases);
  // At the converged point many bounds are weakly active (multiplier and slack both ~ sqrt of
  // the IPM's complementarity), so "active" is ambiguous and the fixed-active-set solution is not
  // unique in its choice: reported, the residuals above are the gated measure there.
  if (nc > 0) {
    // Reported: where the description's general rows bind (Ipopt's multiplier above 1e-6 with
    // the row at its bound), so a pass of the nlp.* checks is known to cover active rows.
    Check& g = r.add("nlp.general_rows_active", general_active_total, 0.0, false,
                     general_active_total > 0
                         ? "active (stage, row) pairs at Ipopt's solutions: " + general_detail
                         : fmt::format("none of the {} general rows is active in any case", nc));
    g.extra = general_cases;
  }
  r.add("qp.solution_diff_at_optimum", qp_diff_converged, 0.0, false,
        "as qp.max_solution_diff on the QP at the converged SQP point (degenerate active set)");
}

}  // namespace loong::validation
