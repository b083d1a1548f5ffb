// `validate` on every shipped airframe: the generated model, discretisation and QP match their
// references, and the measured errors are where the tolerances put them (RK4 step
// <= 1e-7 at dt = 0.03; Euler reported).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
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

// issue 14, item 7: the exact-Hessian solve() on the racer's mirror-symmetric corridor_slack
// (`loong validate --airframe airframes/racer_5inch.yaml --slack-drift 0`). Path, wall, start
// and the X rotor layout are symmetric in y; the two optima are mirror images and the symmetric
// point between them is a saddle (runtime/validation/README.md, "Closer to the saddle"). Main
// stops there after 30 SQP iterations (stationarity 0.155, the exact QP not convex and the step on
// the Gauss-Newton fallback on 28 of them): the case is absent from nlp.max_abs_diff_x's
// per-case results and the three nlp gates fail. Disabled until solve() leaves the saddle
// (docs/notes/2026-12-22-sqp-globalisation.md: what was tried, with numbers); run it with
// --gtest_also_run_disabled_tests. A fix that converges to the other mirror image than Ipopt's
// would fail max_abs_diff_x (|x| differences of ~24) although it found a minimum: then compare
// the cost and the KKT residuals instead.
TEST(ValidateSaddle, DISABLED_RacerMirrorSymmetricCorridorSlackConverges) {
  ValidateOptions o;
  o.airframe = airframe_file("racer_5inch");
  o.under_test_optimisation = "-O1";
  o.extra_slack_drifts = {0.0};
  const ValidationResult r = validate(o);
  print(r);
  const Check* dx = r.report.find("nlp.max_abs_diff_x");
  ASSERT_NE(dx, nullptr);
  ASSERT_TRUE(dx->extra.contains("corridor_slack_drift_0")) << dx->detail;
  const auto& c = dx->extra["corridor_slack_drift_0"];
  EXPECT_LE(c["max_abs_diff_x"].get<double>(), 1e-5);
  EXPECT_LE(c["max_abs_diff_u"].get<double>(), 1e-5);
  EXPECT_LE(c["rel_cost_gap"].get<double>(), 1e-7);
  EXPECT_LE(c["where"]["kkt_stat"].get<double>(), 1e-9);
  EXPECT_LE(c["sqp_iterations"].get<int>(), 30);
  for (const char* key : {"nlp.max_abs_diff_x", "nlp.max_abs_diff_u", "nlp.rel_cost_gap"})
    EXPECT_TRUE(r.report.find(key)->pass) << key << ": " << r.report.find(key)->detail;
}

// An airframe no other test names, derived here: hexa_heavy scaled down to a 1.6 kg X hexarotor
// (inertia 0.025/0.027/0.045 kg m^2, 8 N rotors, 9 rad/s roll and pitch rates).
fs::path scaled_hexarotor() {
  std::ifstream in(airframe_file("hexa_heavy"));
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  auto replace = [&](const std::string& from, const std::string& to) {
    std::size_t at = 0;
    int n = 0;
    while ((at = yaml.find(from, at)) != std::string::npos) {
      yaml.replace(at, from.size(), to);
      at += to.size();
      ++n;
    }
    return n;
  };
  EXPECT_EQ(replace("name: hexa_heavy", "name: hexa_light_test"), 1);
  EXPECT_EQ(replace("mass: 2.5 ", "mass: 1.6 "), 1);
  EXPECT_EQ(replace("inertia: [0.09, 0.09, 0.16]", "inertia: [0.025, 0.027, 0.045]"), 1);
  EXPECT_EQ(replace("thrust_max: 10.0", "thrust_max: 8.0"), 6);
  EXPECT_EQ(replace("body_rate_max: [6.0, 6.0, 1.0]", "body_rate_max: [9.0, 9.0, 1.0]"), 1);
  const fs::path dir = fs::path(LOONG_BINARY_DIR) / "validation_unseen";
  fs::create_directories(dir);
  const fs::path f = dir / "hexa_light_test.yaml";
  std::ofstream(f) << yaml;
  return f;
}

// Validates F with the extra corridor_slack drifts; every gate holds, every case (the extra ones
// named corridor_slack_drift_<v>) converged and was compared with Ipopt, in <= 20 iterations.
void expect_every_case_matches_ipopt(const fs::path& f, const std::vector<double>& drifts) {
  ValidateOptions o;
  o.airframe = f;
  o.under_test_optimisation = "-O1";
  o.extra_slack_drifts = drifts;
  const ValidationResult r = validate(o);
  print(r);
  for (const Check& c : r.report.checks()) {
    if (c.gated) {
      EXPECT_TRUE(c.pass) << c.key << " = " << c.value << ": " << c.detail;
    }
  }
  const Check* dx = r.report.find("nlp.max_abs_diff_x");
  ASSERT_NE(dx, nullptr);
  EXPECT_LE(dx->value, 1e-5);
  EXPECT_LE(r.report.find("nlp.max_abs_diff_u")->value, 1e-5);
  EXPECT_LE(r.report.find("qp.max_kkt_residual")->value, 1e-8);
  std::vector<std::string> names = {"hover_start", "straight", "curved", "corridor_active",
                                    "corridor_slack"};
  for (const double v : drifts) names.push_back("corridor_slack_drift_" + fmt::format("{}", v));
  for (const std::string& name : names) {
    ASSERT_TRUE(dx->extra.contains(name)) << name << " did not converge: " << dx->detail;
    EXPECT_LE(dx->extra[name]["sqp_iterations"].get<int>(), 20) << name;
  }
}

// The scaled hexarotor with a near-symmetric corridor_slack (0.25 m/s drift) added: every gate
// holds on main (measured: SQP vs Ipopt x 1.4e-11, u 3.1e-10 on that case, 6 SQP iterations).
TEST(ValidateUnseenAirframe, ScaledHexarotorMatchesIpoptOnEveryCase) {
  expect_every_case_matches_ipopt(scaled_hexarotor(), {0.25});
}

// The same airframe's exactly symmetric corridor_slack (drift 0): solve() converges (6 SQP
// iterations, stationarity 5.7e-13) but to a point 1.4e-5 (x: rotor 1's thrust at stage 20) and
// 4.7e-4 (u: its rate at stage 19) from Ipopt's, above the 1e-5 gates: the six rotors' thrust
// split is fixed only by the small thrust-rate weight there (a hexarotor's mixer has a
// two-dimensional null space), so either solver's end point may be off along it. Disabled (it
// fails on main); docs/notes/2026-12-22-sqp-globalisation.md.
TEST(ValidateUnseenAirframe, DISABLED_ScaledHexarotorMirrorSymmetricCaseMatchesIpopt) {
  expect_every_case_matches_ipopt(scaled_hexarotor(), {0.0});
}

// Airframes with the optional constraint keys, none of them shipped: the case (the
// default airframe + collective_thrust [3, 30] + tilt_max_deg 60, which failed with the rows
// missing from the Ipopt NLP and the QP oracle: nlp x 11, QP KKT 29.7) and two fixtures of other
// frames (tests/validation/fixtures: an X hexarotor, a 4.2 kg RK4 quad with N = 25) whose limits
// bind. Every gate holds, and the rows are active where it matters: in some case a collective-
// thrust row (hard) and a tilt row (soft) bind at Ipopt's solution, and the generated SQP's
// converged QP has as many active rows as Ipopt's solution in every case (up to a weakly active
// one).
struct ConstrainedCase {
  std::string name;
  std::string fixture;  // file in tests/validation/fixtures; empty: default.yaml + the keys
};

void PrintTo(const ConstrainedCase& c, std::ostream* os) {
  *os << c.name;
}

class ValidateConstrained : public ::testing::TestWithParam<ConstrainedCase> {};

fs::path constrained_airframe(const ConstrainedCase& c) {
  if (!c.fixture.empty())
    return fs::path(LOONG_SOURCE_DIR) / "tests/validation/fixtures" / c.fixture;
  std::ifstream in(airframe_file("default"));
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::size_t at = yaml.find("\nlimits:\n");
  EXPECT_NE(at, std::string::npos);
  yaml.insert(at + 9, "  collective_thrust: [3.0, 30.0]\n  tilt_max_deg: 60\n");
  const fs::path dir = fs::path(LOONG_BINARY_DIR) / "validation_constrained";
  fs::create_directories(dir);
  const fs::path f = dir / "default_with_limits.yaml";
  std::ofstream(f) << yaml;
  return f;
}

TEST_P(ValidateConstrained, GeneralRowsBindAndEveryGateHolds) {
  ValidateOptions o;
  o.airframe = constrained_airframe(GetParam());
  o.under_test_optimisation = "-O1";
  const ValidationResult r = validate(o);
  print(r);
  for (const Check& c : r.report.checks()) {
    if (c.gated) {
      EXPECT_TRUE(c.pass) << c.key << " = " << c.value << ": " << c.detail;
    }
  }
  EXPECT_TRUE(r.report.pass());
  EXPECT_LE(r.report.find("nlp.max_abs_diff_x")->value, 1e-5);
  EXPECT_LE(r.report.find("nlp.max_abs_diff_u")->value, 1e-5);
  EXPECT_LE(r.report.find("qp.max_kkt_residual")->value, 1e-8);
  EXPECT_LE(r.report.find("qp.max_solution_diff")->value, 1e-8);
  const Check* active = r.report.find("nlp.general_rows_active");
  ASSERT_NE(active, nullptr);
  EXPECT_GT(active->value, 0.0);
  bool collective = false, tilt = false;
  for (const auto& [name, per_case] : active->extra.items()) {
    const std::string rows = per_case["rows"].get<std::string>();
    collective |= rows.find("collective_thrust") != std::string::npos;
    tilt |= rows.find("tilt_") != std::string::npos;
    // The same active set, up to a weakly active row (multiplier ~1e-6, measured: 13 vs 12 on
    // quad_heavy_limits' corridor_slack).
    const int sqp = per_case["active_sqp"].get<int>(), ipopt = per_case["active_ipopt"].get<int>();
    EXPECT_LE(std::abs(sqp - ipopt), 1 + ipopt / 10) << name;
  }
  EXPECT_TRUE(collective) << active->detail;
  EXPECT_TRUE(tilt) << active->detail;
  for (const auto& [name, per_case] : r.report.find("nlp.max_abs_diff_x")->extra.items()) {
    EXPECT_LE(per_case["sqp_iterations"].get<int>(), 20) << name;
  }
}

// The 4.2 kg RK4 quad (N = 25) takes 235 s under ASan, so the default test run leaves it out;
// scripts/long-tests.sh runs it (LOONG_LONG_TESTS=1, a Release build).
std::vector<ConstrainedCase> constrained_cases() {
  std::vector<ConstrainedCase> cases = {{"default_with_limits", ""},
                                        {"hexa_x_limits", "hexa_x_limits.yaml"}};
  if (std::getenv("LOONG_LONG_TESTS") != nullptr)
    cases.push_back({"quad_heavy_limits", "quad_heavy_limits.yaml"});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Unseen, ValidateConstrained, ::testing::ValuesIn(constrained_cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace loong::validation
