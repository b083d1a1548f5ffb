// `loong validate`: generated code of an airframe against CVODE, Ipopt and a SuiteSparse KKT
// oracle (runtime/validation). Prints the checks, optionally writes JSON and a Markdown + SVG
// report; exits 1 when a gated check fails.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "plot/atomic_file.hpp"
#include "validation/validate.hpp"

namespace loong::cli {

namespace {

struct ValidateArgs {
  std::string airframe, json, report, generated, work_dir;
  bool keep = false;
  bool gauss_newton = false;
  bool no_polish = false;
  bool qp_tol_absolute = validation::ValidateOptions{}.sqp_qp_tol_absolute;
  double sqp_qp_tol = validation::ValidateOptions{}.sqp_qp_tol;
  double sqp_kkt_tol = validation::ValidateOptions{}.sqp_kkt_tol;
  std::vector<double> slack_drifts;
  int sqp_max_iter = validation::ValidateOptions{}.sqp_max_iter;
};

int run_validate(const ValidateArgs& a) {
  validation::ValidateOptions o;
  o.airframe = a.airframe;
  o.generated_dir = a.generated;
  o.work_dir = a.work_dir;
  o.keep_work_dir = a.keep || !a.work_dir.empty();
  o.sqp_exact_hessian = !a.gauss_newton;
  o.sqp_qp_polish = !a.no_polish;
  o.sqp_qp_tol = a.sqp_qp_tol;
  o.sqp_qp_tol_absolute = a.qp_tol_absolute;
  o.sqp_kkt_tol = a.sqp_kkt_tol;
  o.extra_slack_drifts = a.slack_drifts;
  o.sqp_max_iter = a.sqp_max_iter;
  const validation::ValidationResult r = validation::validate(o);
  std::cout << fmt::format("loong validate: {} ({}, integrator {} x{})\n", r.airframe_name,
                           r.airframe_source, r.integrator, r.integrator_steps);
  for (const validation::Check& c : r.report.checks()) {
    const std::string value = std::isnan(c.value) ? "n/a" : fmt::format("{:.3e}", c.value);
    const std::string tol = c.gated ? fmt::format("<= {:.1e}", c.tolerance) : "(reported)";
    std::cout << fmt::format("  {:<6} {:<38} {:>10} {:>12}  {}\n", c.pass ? "ok" : "FAIL", c.key,
                             value, tol, c.detail);
  }
  std::cout << fmt::format("{} in {:.1f} s\n", r.report.pass() ? "PASS" : "FAIL", r.seconds);
  if (!a.json.empty()) {
    nlohmann::json j = r.report.to_json();
    j["airframe"] = r.airframe_name;
    j["airframe_integrator"] = r.integrator;  // "integrator" is the group of checks
    j["airframe_integrator_steps"] = r.integrator_steps;
    j["seconds"] = r.seconds;
    const std::filesystem::path parent = std::filesystem::path(a.json).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    plot::write_file_atomically(a.json, j.dump(2) + "\n");
  }
  if (!a.report.empty()) validation::write_report(r, a.report);
  return r.report.pass() ? 0 : 1;
}

}  // namespace

void register_validate(CLI::App& app, CommandList& commands) {
  auto* sub = app.add_subcommand(
      "validate", "check an airframe's generated code against CVODE, Ipopt and a KKT oracle");
  auto args = std::make_shared<ValidateArgs>();
  sub->add_option("--airframe", args->airframe,
                  "airframe file (YAML); default: the built-in paper platform");
  sub->add_option("--json", args->json, "write the checks as JSON here");
  sub->add_option("--report", args->report, "write report.md and SVG plots into this folder");
  sub->add_option("--generated", args->generated,
                  "validate this generated folder instead of generating one (the reference is "
                  "always generated fresh from --airframe)");
  sub->add_option("--work-dir", args->work_dir, "scratch folder (kept); default: a temp folder");
  sub->add_flag("--keep-work-dir", args->keep, "keep the temporary scratch folder");
  sub->add_flag("--gauss-newton", args->gauss_newton,
                "run the generated SQP with its Gauss-Newton Hessian (default: exact Hessian)");
  sub->add_flag("--no-polish", args->no_polish,
                "do not polish the generated QP's solutions on their active set");
  sub->add_option("--sqp-qp-tol", args->sqp_qp_tol,
                  "QP tolerance of the generated SQP in the comparison with Ipopt")
      ->check(CLI::PositiveNumber);
  sub->add_option("--sqp-qp-tol-absolute", args->qp_tol_absolute,
                  "1: that QP tolerance is absolute, 0: stationarity and complementarity relative "
                  "to the gradient scale");
  sub->add_option("--sqp-kkt-tol", args->sqp_kkt_tol, "KKT stopping tolerance of that SQP")
      ->check(CLI::PositiveNumber);
  sub->add_option("--slack-drift", args->slack_drifts,
                  "extra corridor_slack cases with these sideways drifts in m/s (0: the "
                  "mirror-symmetric case with a saddle between two optima)");
  sub->add_option("--sqp-max-iter", args->sqp_max_iter,
                  "SQP iteration cap of that SQP (default 30)")
      ->check(CLI::PositiveNumber);
  commands.emplace_back(sub, [args] { return run_validate(*args); });
}

}  // namespace loong::cli
