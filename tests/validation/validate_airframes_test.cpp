// `validate` on every shipped airframe: the generated model, discretisation and QP match their
// references, and the measured errors are where the tolerances put them (RK4 step
// <= 1e-7 at dt = 0.03; Euler reported).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "validation/validate.hpp"

namespace loong::validation {
namespace {

namespace fs = std::filesystem;

fs::path airframe_file(const std::string& stem) {
  return fs::path(LOONG_SOURCE_DIR) / "airframes" / (stem + ".yaml");
}

void print(const ValidationResult& r) {
  for (const Check& c : r.report.checks()) {
    std::cout << c.key << " = " << c.value << " (tol " << c.tolerance << ", "
              << (c.pass ? "pass" : "FAIL") << ") " << c.detail << "\n";
    if (!c.extra.is_null()) std::cout << "    " << c.extra.dump() << "\n";
  }
  for (const std::string& n : r.notes) std::cout << "  " << n << "\n";
}

struct AirframeCase {
  std::string stem;
  // RK4 one-step gate on the gated flight states: the 1e-7 on every airframe. The 5-inch
  // racer's small inertia (0.0025 kg m^2) makes one RK4 step of 0.03 s 7.4e-7 off the exact flow;
  // it ships with two sub-steps (mpcc.integrator_steps: 2, 4.8e-8), composed at run time.
  double rk4_step_tol;
  // Test-only variants of corridor_slack (ValidateOptions::extra_slack_drifts). The racer's with
  // a 0.5 m/s drift: close to the mirror-symmetric case, where generated SQP's exact-Hessian
  // QPs broke down numerically under the corridor barrier weights and its solve() stopped at 30
  // iterations with stationarity 1.5e-2 (templates/sqp/sqp_rti.c, lrti_qp_try).
  std::vector<double> extra_slack_drifts = {};
};

void PrintTo(const AirframeCase& c, std::ostream* os) {
  *os << c.stem;
}

class ValidateAirframe : public ::testing::TestWithParam<AirframeCase> {};

// Every gate holds on every shipped airframe: the code-correctness checks, the generated SQP
// (exact Hessian, polished QPs) against Ipopt at 1e-5 / 1e-5 / 1e-7, the QP's KKT residuals at
// 1e-8 and its solution against the UMFPACK KKT solve at 1e-8 (runtime/validation/README.md).
TEST_P(ValidateAirframe, GeneratedCodeMatchesTheReferences) {
  ValidateOptions o;
  o.airframe = airframe_file(GetParam().stem);
  o.under_test_optimisation = "-O1";  // compile time (the racer's RK4 x2); same IEEE results
  o.extra_slack_drifts = GetParam().extra_slack_drifts;
  const ValidationResult r = validate(o);
  print(r);
  for (const char* key : {"integrator.rk4_horizon_max_err", "integrator.generated_scheme_max_err",
                          "model.f_max_err", "nlp.ipopt_failures"}) {
    const Check* c = r.report.find(key);
    ASSERT_NE(c, nullptr) << key;
    EXPECT_TRUE(c->pass) << key << " = " << c->value << ": " << c->detail;
  }
  // Every case on every airframe, the racer's corridor_slack included (its generated SQP stopped
  // at 30 iterations with stationarity 2e-2 while the case was mirror-symmetric, see
  // runtime/validation/mpcc_case.cpp): a case the SQP does not solve fails these checks.
  for (const char* key : {"nlp.max_abs_diff_x", "nlp.max_abs_diff_u", "nlp.rel_cost_gap",
                          "qp.max_kkt_residual", "qp.max_solution_diff"}) {
    const Check* c = r.report.find(key);
    ASSERT_NE(c, nullptr) << key;
    EXPECT_TRUE(c->pass) << key << " = " << c->value << ": " << c->detail;
  }
  // Each case converged in the SQP's Newton regime, far below the iteration cap.
  const Check* dx = r.report.find("nlp.max_abs_diff_x");
  for (const double drift : GetParam().extra_slack_drifts) {
    const std::string name = "corridor_slack_drift_" + fmt::format("{}", drift);
    EXPECT_TRUE(dx->extra.contains(name)) << name << " was not compared with Ipopt";
  }
  for (const auto& [name, per_case] : dx->extra.items()) {
    ASSERT_TRUE(per_case.contains("sqp_iterations")) << name;
    EXPECT_LE(per_case["sqp_iterations"].get<int>(), 20) << name;
  }
  const Check* rk4 = r.report.find("integrator.rk4_step_max_err");
  const Check* euler = r.report.find("integrator.euler_step_max_err");
  ASSERT_NE(rk4, nullptr);
  ASSERT_NE(euler, nullptr);
  EXPECT_LE(rk4->value, GetParam().rk4_step_tol);
  // Euler's local error is O(dt^2): orders of magnitude above RK4's, yet bounded.
  EXPECT_GT(euler->value, 1000.0 * rk4->value);
  EXPECT_LT(euler->value, 1.0);
  // The QPs the generated solver solved satisfy their KKT conditions (checked from the data).
  const Check* kkt = r.report.find("qp.max_kkt_residual");
  ASSERT_NE(kkt, nullptr);
  EXPECT_LE(kkt->value, 1e-8) << kkt->detail;
  // The tolerances are the issue's, not looser.
  EXPECT_LE(r.report.find("nlp.max_abs_diff_x")->tolerance, 1e-5);
  EXPECT_LE(r.report.find("nlp.max_abs_diff_u")->tolerance, 1e-5);
  EXPECT_LE(r.report.find("nlp.rel_cost_gap")->tolerance, 1e-7);
  EXPECT_LE(r.report.find("qp.max_solution_diff")->tolerance, 1e-8);
}

INSTANTIATE_TEST_SUITE_P(Shipped, ValidateAirframe,
                         ::testing::Values(AirframeCase{"default", 1e-7},
                                           AirframeCase{"racer_5inch", 1e-7, {0.5}},
                                           AirframeCase{"hexa_heavy", 1e-7},
                                           AirframeCase{"quad_plus_7inch", 1e-7}),
                         [](const auto& info) { return info.param.stem; });

}  // namespace
}  // namespace loong::validation
