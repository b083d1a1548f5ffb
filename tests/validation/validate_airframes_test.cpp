// `validate` on every shipped airframe: every gated check passes, and the measured errors are
// where the tolerances put them (RK4 step <= 1e-7 at dt = 0.03; Euler reported).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>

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

class ValidateAirframe : public ::testing::TestWithParam<std::string> {};

TEST_P(ValidateAirframe, IntegratorAndOptimiserChecksPass) {
  ValidateOptions o;
  o.airframe = airframe_file(GetParam());
  const ValidationResult r = validate(o);
  print(r);
  for (const char* key : {"integrator.rk4_step_max_err", "integrator.rk4_horizon_max_err",
                          "integrator.generated_scheme_max_err", "model.f_max_err",
                          "nlp.ipopt_failures"}) {
    const Check* c = r.report.find(key);
    ASSERT_NE(c, nullptr) << key;
    EXPECT_TRUE(c->pass) << key << " = " << c->value << ": " << c->detail;
  }
  const Check* rk4 = r.report.find("integrator.rk4_step_max_err");
  const Check* euler = r.report.find("integrator.euler_step_max_err");
  ASSERT_NE(euler, nullptr);
  EXPECT_LE(rk4->value, 1e-7);
  // Euler's local error is O(dt^2): orders of magnitude above RK4's, yet bounded.
  EXPECT_GT(euler->value, 100.0 * rk4->value);
  EXPECT_LT(euler->value, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Shipped, ValidateAirframe,
                         ::testing::Values("default", "racer_5inch", "hexa_heavy"));

}  // namespace
}  // namespace loong::validation
