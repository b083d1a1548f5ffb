// The sub-step count `validate` suggests when the RK4 one-stage gate fails: RK4's truncation error
// is h^5 per sub-step, so m sub-steps of dt / m make the stage error fall as m^-4.
#include <gtest/gtest.h>

#include <cmath>

#include "validation/integrator_check.hpp"

namespace loong::validation {
namespace {

TEST(Rk4SubSteps, SuggestionClearsTheGateWithMargin) {
  // racer_5inch measured: 7.4e-7 with one sub-step, 4.8e-8 with two (m^-4 predicts 4.6e-8).
  EXPECT_EQ(rk4_sub_steps_for(7.4e-7, 1e-7, 1), 2);
  // A 3-inch airframe with two sub-steps at 7.3e-7: three give 1.4e-7 (fails), four 4.6e-8.
  EXPECT_EQ(rk4_sub_steps_for(7.3e-7, 1e-7, 2), 4);
  for (int m = 1; m <= 4; ++m) {
    for (double err : {1.1e-7, 3e-7, 1e-6, 5e-6}) {
      const int k = rk4_sub_steps_for(err, 1e-7, m);
      EXPECT_GT(k, m);
      if (k < 16) {
        EXPECT_LE(err * std::pow(double(m) / k, 4), 1e-7 / 1.5 * (1 + 1e-12));
      }
      if (k > m + 1) {
        EXPECT_GT(err * std::pow(double(m) / (k - 1), 4), 1e-7 / 1.5);
      }
    }
  }
}

TEST(Rk4SubSteps, PassingOrUnmeasuredErrorsKeepTheStepsAndTheKeyRangeCaps) {
  EXPECT_EQ(rk4_sub_steps_for(5e-8, 1e-7, 3), 3);
  EXPECT_EQ(rk4_sub_steps_for(std::nan(""), 1e-7, 2), 2);
  EXPECT_EQ(rk4_sub_steps_for(1.0, 1e-7, 1), 16);
}

}  // namespace
}  // namespace loong::validation
