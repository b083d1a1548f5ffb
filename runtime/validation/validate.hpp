#pragma once
// `loong validate`: the proof that the generated code of an airframe is right.
//
//  1. integrator: the generated discrete model (the folder's <name>_stage, and the other
//     integrator generated fresh) against CVODE on the reference continuous model, one step and
//     a horizon, from the flight states; the folder's F against the same scheme on the reference
//     model; the folder's continuous <name>_f against the reference one.
//  2. nlp: the generated SQP iterated to convergence against Ipopt on the MPCC cases.
//  3. qp: the generated QP solver against a UMFPACK KKT solve on the real linearisations.
//
// The reference side (reference_code.hpp) is always generated fresh from the airframe file; the
// side under test is a generated folder (fresh, or the user's --generated DIR).
#include <filesystem>
#include <string>
#include <vector>

#include "reference/cvode_integrator.hpp"
#include "reference/ipopt_nlp.hpp"
#include "validation/check_report.hpp"
#include "validation/mpcc_nlp.hpp"

namespace loong::validation {

struct Tolerances {
  double rk4_step = 1e-7;     // issue 4: rk4 one-step max error at dt = 0.03
  double rk4_horizon = 1e-4;  // rk4 over the N-step horizon with a varying input (accumulated)
  double scheme = 1e-10;      // generated F vs the same scheme on the reference model (rel.)
  double model = 1e-12;       // generated f vs reference f (relative)
  double nlp_x = 1e-5, nlp_u = 1e-5;
  double nlp_rel_cost = 1e-7;
  double qp_kkt = 1e-8;
  double qp_solution = 1e-8;  // issue 3: generated QP vs fixed-active-set UMFPACK (relative)
};

// Adams at rtol 1e-12 / atol 1e-14: the reference must be far below the 1e-7 it judges.
reference::CvodeOptions reference_cvode_options();

struct ValidateOptions {
  std::filesystem::path airframe;       // YAML file (empty: the built-in paper platform)
  std::filesystem::path generated_dir;  // code under test; empty: generate it fresh
  std::filesystem::path work_dir;       // scratch; empty: a fresh folder under the temp dir
  bool keep_work_dir = false;
  int max_states = -1;  // use only the first n flight states (tests); -1: all
  int max_cases = -1;   // use only the first n MPCC cases; -1: all
  // Test-only variants of corridor_slack with these sideways drifts in m/s (mpcc_case.hpp),
  // appended after the five cases (max_cases counts them too).
  std::vector<double> extra_slack_drifts;
  int sqp_max_iter = 30;  // Newton SQP: 5-10 iterations where it converges
  // -O level of the code under test. -O2 as an embedder builds it; tests use -O1: the racer's
  // 0.64 MB of RK4 stage functions (sub-steps composed at run time) take ~37 s of CPU at -O3,
  // ~12 s at -O1 (strict C99, no fast-math: the same IEEE results).
  std::string under_test_optimisation = "-O2";
  // The generated solver's options for the comparison: QP tolerance (all four residuals) and the
  // SQP's KKT stopping tolerance.
  // QP: absolute 1e-8 (lam * t in cost units), so that the IPM's active set is clear-cut for
  // the polish. SQP: scaled KKT 1e-10 (Newton: the iterate that meets it is usually far below;
  // lower is not reachable on every case: a bound violated by 3e-13 under a corridor-slack
  // multiplier of 1e6 is 1e-11 of complementarity relative to the gradient scale 3e4).
  double sqp_qp_tol = 1e-8;
  double sqp_kkt_tol = 1e-10;
  bool sqp_exact_hessian = true;    // Newton SQP (quadratic); false: Gauss-Newton
  bool sqp_qp_tol_absolute = true;  // sqp_qp_tol absolute (lam * t in cost units)
  bool sqp_qp_polish = true;        // polish every QP solution on its active set
  Tolerances tol;
  reference::CvodeOptions cvode = reference_cvode_options();
  reference::IpoptOptions ipopt = reference_ipopt_options();
};

// Series for the report's plots.
struct PlotSeries {
  std::string file, title, x_label, y_label;
  std::vector<std::string> names;
  std::vector<std::vector<double>> x, y;
};

struct ValidationResult {
  std::string airframe_name, airframe_source, integrator;
  int integrator_steps = 1;  // mpcc.integrator_steps
  Report report;
  std::vector<PlotSeries> plots;
  std::vector<std::string> notes;  // lines for the Markdown report
  double seconds = 0.0;
};

// Never throws for a numerical failure (those are failed checks); throws std::runtime_error for
// a bad airframe file, a missing/uncompilable generated folder or an unusable work directory.
ValidationResult validate(const ValidateOptions& options);

// Writes report.md, validation.json and the SVG plots into dir.
void write_report(const ValidationResult& result, const std::filesystem::path& dir);

}  // namespace loong::validation
