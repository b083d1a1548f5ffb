#include "validation/validate.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <random>

#include "airframe/airframe.hpp"
#include "models/quadrotor.hpp"
#include "plot/atomic_file.hpp"
#include "plot/line_plot.hpp"
#include "validation/constraint_check.hpp"
#include "validation/flight_states.hpp"
#include "validation/generated_folder.hpp"
#include "validation/integrator_check.hpp"
#include "validation/mpcc_case.hpp"
#include "validation/reference_code.hpp"
#include "validation/solver_check.hpp"

namespace loong::validation {
namespace {

namespace fs = std::filesystem;

// The scratch folder, removed on exit unless the caller keeps it.
class WorkDir {
 public:
  WorkDir(const fs::path& requested, const std::string& name, bool keep) : keep_(keep) {
    if (!requested.empty()) {
      path_ = requested;
    } else {
      std::random_device rd;
      path_ = fs::temp_directory_path() /
              fmt::format("loong_validate_{}_{}_{:08x}", name, static_cast<long>(getpid()), rd());
    }
    fs::create_directories(path_);
  }
  ~WorkDir() {
    if (keep_) return;
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  WorkDir(const WorkDir&) = delete;
  WorkDir& operator=(const WorkDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
  bool keep_;
};

std::vector<double> row(const Eigen::MatrixXd& m, int r) {
  std::vector<double> v(static_cast<std::size_t>(m.cols()));
  for (Eigen::Index c = 0; c < m.cols(); ++c) v[static_cast<std::size_t>(c)] = m(r, c);
  return v;
}

std::vector<double> times(int n, double dt) {
  std::vector<double> t(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) t[static_cast<std::size_t>(k)] = k * dt;
  return t;
}

// One check from the per-block errors of a comparison over the selected states (gated: 1 the
// RK4-gated set, 0 the others, -1 all).
Check* add_block_check(Report& report, const std::string& key, const DiscreteComparison& cmp,
                       const std::vector<FlightState>& states, int selection, bool horizon,
                       double tol, bool gated, const std::string& what) {
  if (!cmp.ok) {
    report.add_failure(key, tol, gated, cmp.failure);
    return nullptr;
  }
  const BlockErrors e =
      horizon ? cmp.max_horizon(states, selection) : cmp.max_step(states, selection);
  Check& c = report.add(key, e.max(), tol, gated,
                        fmt::format("{}: p {:.1e} m, q {:.1e}, v {:.1e} m/s, w {:.1e} rad/s, "
                                    "rest {:.1e}",
                                    what, e.p, e.q, e.v, e.w, e.rest));
  c.extra = {{"blocks", e.to_json()}, {"per_state", nlohmann::json::object()}};
  const nlohmann::json per_state = cmp.per_state(states, selection);
  for (const auto& [state, v] : per_state.items()) {
    c.extra["per_state"][state] = v[horizon ? "horizon" : "step"];
  }
  return &c;
}

void integrator_checks(const airframe::Airframe& af, const ReferenceCode& ref,
                       const CompiledCode& under, const ValidateOptions& o, ValidationResult& res) {
  const ocp::OcpProblem& pb = ref.mpcc.problem;
  const std::string name = af.params.name;
  std::vector<FlightState> states = flight_states(af);
  if (o.max_states >= 0 && o.max_states < static_cast<int>(states.size())) {
    states.resize(static_cast<std::size_t>(o.max_states));
  }
  std::vector<Eigen::MatrixXd> inputs;
  for (const FlightState& s : states) inputs.push_back(varying_inputs(af, s.u, pb.horizon));
  const ContinuousModel model{ref.model_f, ref.model_jac_x, ref.jac_x_pattern, pb.nx(), pb.nu()};
  const CvodeReference cvode = run_cvode(model, states, inputs, pb.dt, o.cvode);

  const bool own_rk4 = pb.integrator == ocp::Integrator::RK4;
  const CFunction tested = under.function(name + "_stage");
  const CFunction& euler = own_rk4 ? ref.euler_stage : tested;
  const CFunction& rk4 = own_rk4 ? tested : ref.rk4_stage;
  // Both schemes use the airframe's sub-steps: the "fresh" one is the other scheme on the same
  // stage discretisation.
  const std::string sub =
      pb.integrator_steps > 1 ? fmt::format(", {} sub-steps", pb.integrator_steps) : "";
  const std::string euler_src =
      (own_rk4 ? "fresh Euler" : "generated (Euler") + sub + (own_rk4 ? "" : ")");
  const std::string rk4_src =
      (own_rk4 ? "generated (RK4" : "fresh RK4") + sub + (own_rk4 ? ")" : "");
  const DiscreteComparison ce = compare_discrete(euler, pb.nx(), pb.np(), states, cvode);
  const DiscreteComparison cr = compare_discrete(rk4, pb.nx(), pb.np(), states, cvode);
  Report& r = res.report;
  const Tolerances& t = o.tol;
  Check* rk4_step = add_block_check(r, "integrator.rk4_step_max_err", cr, states, 1, false,
                                    t.rk4_step, true, rk4_src);
  if (rk4_step && !rk4_step->pass) {
    // The detail names the sub-step count that clears the gate (racer_5inch: 7.4e-7 -> 4.8e-8
    // from 1 to 2 sub-steps, the m^-4 of RK4's truncation error within 7 %).
    const int m = pb.integrator_steps;
    const int k = rk4_sub_steps_for(rk4_step->value, rk4_step->tolerance, m);
    if (k > m) {
      rk4_step->detail += fmt::format(
          "; RK4's stage error falls as m^-4 with the sub-steps: mpcc.integrator_steps: {} "
          "should give about {:.1e}",
          k, rk4_step->value * std::pow(double(m) / k, 4));
    }
  }
  add_block_check(r, "integrator.rk4_horizon_max_err", cr, states, 1, true, t.rk4_horizon, true,
                  rk4_src);
  add_block_check(r, "integrator.rk4_step_err_at_rate_limit", cr, states, 0, false, 0.0, false,
                  rk4_src + ", body rates at 90 % of the limits (RK4 truncation error)");
  add_block_check(r, "integrator.rk4_horizon_err_at_rate_limit", cr, states, 0, true, 0.0, false,
                  rk4_src + ", body rates at 90 % of the limits");
  add_block_check(r, "integrator.euler_step_max_err", ce, states, -1, false, 0.0, false, euler_src);
  add_block_check(r, "integrator.euler_horizon_max_err", ce, states, -1, true, 0.0, false,
                  euler_src);

  const double scheme =
      scheme_max_err(tested, pb.np(), model, own_rk4, pb.dt, pb.integrator_steps, states);
  r.add("integrator.generated_scheme_max_err", scheme, t.scheme, true,
        fmt::format("{}_stage F vs {} ({} sub-step{}) on the reference model (relative)", name,
                    own_rk4 ? "RK4" : "Euler", pb.integrator_steps,
                    pb.integrator_steps > 1 ? "s" : ""));
  res.notes.push_back(constraint_checks(pb, under, states, ConstraintCheckTolerances{}, r));
  if (under.has(name + "_f")) {
    r.add("model.f_max_err", model_max_err(under.function(name + "_f"), model, states), t.model,
          true, fmt::format("{}_f vs the reference continuous model (relative)", name));
  } else {
    r.add_failure("model.f_max_err", t.model, true,
                  fmt::format("the generated folder has no {}_f", name));
  }

  // Plots: position over the horizon, CVODE vs both discrete models, per state.
  const std::vector<double> tk = times(cvode.steps + 1, pb.dt);
  for (std::size_t s = 0; s < states.size(); ++s) {
    if (!cvode.states[s].ok) continue;
    PlotSeries p;
    p.file = "integrator_" + states[s].name + ".svg";
    p.title = fmt::format("{}: position from '{}' (N = {}, varying input)", name, states[s].name,
                          cvode.steps);
    p.x_label = "t [s]";
    p.y_label = "position [m]";
    const char* axis[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      p.names.push_back(fmt::format("CVODE {}", axis[i]));
      p.y.push_back(row(cvode.states[s].horizon, i));
      p.names.push_back(fmt::format("Euler {}", axis[i]));
      p.y.push_back(row(ce.predicted[s], i));
      p.names.push_back(fmt::format("RK4 {}", axis[i]));
      p.y.push_back(row(cr.predicted[s], i));
    }
    p.x.assign(p.y.size(), tk);
    res.plots.push_back(std::move(p));
  }
}

}  // namespace

reference::CvodeOptions reference_cvode_options() {
  reference::CvodeOptions c;
  c.method = reference::MultistepMethod::kAdams;
  c.relative_tolerance = 1e-12;
  c.absolute_tolerance = 1e-14;
  return c;
}

ValidationResult validate(const ValidateOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const airframe::Airframe af = o.airframe.empty() ? airframe::Airframe::paper_default()
                                                   : airframe::load_airframe(o.airframe.string());
  ValidationResult res;
  res.airframe_name = af.params.name;
  res.airframe_source = af.source;
  res.integrator = af.mpcc.integrator == airframe::Integrator::RK4 ? "rk4" : "euler";
  res.integrator_steps = af.mpcc.integrator_steps;
  if (!o.generated_dir.empty() && !fs::is_directory(o.generated_dir)) {
    throw std::runtime_error("--generated: folder '" + o.generated_dir.string() +
                             "' does not exist");
  }
  WorkDir work(o.work_dir, af.params.name, o.keep_work_dir);

  fs::path tested_dir = o.generated_dir;
  if (tested_dir.empty()) {
    tested_dir = work.path() / "generated";
    generate_folder(af, tested_dir);
  } else {  // a user's folder: checked against the airframe before anything of it runs
    generate_folder(af, work.path() / "expected");
    check_generated_folder(tested_dir, work.path() / "expected", af.params.name);
  }
  const ReferenceCode ref = build_reference(af, work.path() / "reference");
  const CompiledCode under = compile_generated_folder(
      tested_dir, af.params.name, work.path() / "under_test", o.under_test_optimisation);
  if (!o.generated_dir.empty())
    check_generated_symbols(under, tested_dir, work.path() / "expected", af.params.name);
  res.notes.push_back(fmt::format("code under test: `{}`{}", tested_dir.string(),
                                  o.generated_dir.empty() ? " (generated fresh)" : ""));
  res.notes.push_back(
      fmt::format("reference: generated fresh from the airframe in {:.2f} s, compiled in {:.2f} s",
                  ref.generation_seconds, ref.compile_seconds));

  integrator_checks(af, ref, under, o, res);

  std::vector<MpccCase> cases = mpcc_cases(af, ref.mpcc.problem, o.extra_slack_drifts);
  if (o.max_cases >= 0 && o.max_cases < static_cast<int>(cases.size())) {
    cases.resize(static_cast<std::size_t>(o.max_cases));
  }
  solver_checks(af, ref, under, cases, o, res);

  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

void write_report(const ValidationResult& res, const fs::path& dir) {
  fs::create_directories(dir);
  std::string md = fmt::format("# loong validate: {}\n\n", res.airframe_name);
  md += fmt::format(
      "Airframe `{}` (integrator {}, {} sub-step(s) per stage), {:.1f} s. Result: "
      "**{}**.\n\n",
      res.airframe_source, res.integrator, res.integrator_steps, res.seconds,
      res.report.pass() ? "PASS" : "FAIL");
  md += res.report.markdown_table();
  md += "\n";
  for (const std::string& n : res.notes) md += "- " + n + "\n";
  md += "\n## Plots\n\n";
  for (const PlotSeries& p : res.plots) {
    plot::LinePlot lp;
    lp.title = p.title;
    lp.x_label = p.x_label;
    lp.y_label = p.y_label;
    for (std::size_t i = 0; i < p.y.size(); ++i)
      lp.series.push_back({p.names[i], p.x[i], p.y[i], {}});
    lp.save((dir / p.file).string());
    md += fmt::format("![{}]({})\n\n", p.title, p.file);
  }
  plot::write_file_atomically((dir / "report.md").string(), md);
  plot::write_file_atomically((dir / "validation.json").string(),
                              res.report.to_json().dump(2) + "\n");
}

}  // namespace loong::validation
