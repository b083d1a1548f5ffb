// Integration failures come back as results carrying CVODE's flag and text; bad arguments throw
// std::invalid_argument with a message naming the problem.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "reference/cvode_integrator.hpp"
#include "reference/cvode_status.hpp"

namespace loong::reference {
namespace {

OdeRhs squareRhs() {
  return [](double, const Eigen::VectorXd& x, const Eigen::VectorXd&,
            Eigen::Ref<Eigen::VectorXd> xdot) { xdot(0) = x(0) * x(0); };
}

TEST(CvodeFailure, FiniteTimeBlowUpIsReportedNearTheSingularity) {
  // x' = x^2, x(0) = 2 has x(t) = 2 / (1 - 2t): it blows up at t = 0.5.
  CvodeIntegrator integrator(1, 0, squareRhs());
  const auto r =
      integrator.integrate(Eigen::VectorXd::Constant(1, 2.0), Eigen::VectorXd(0), 0.0, 1.0);
  EXPECT_FALSE(r.success);
  EXPECT_LT(r.flag, 0);
  EXPECT_EQ(r.flag_name, cvodeFlagName(r.flag));
  EXPECT_EQ(r.flag_name.rfind("CV_", 0), 0u) << r.flag_name;
  EXPECT_NE(r.message.find(r.flag_name), std::string::npos) << r.message;
  EXPECT_GT(r.time_reached, 0.49);
  EXPECT_LE(r.time_reached, 0.5);
  // CVODE chases the singularity until its step underflows; that must be flagged as collapse.
  ASSERT_TRUE(r.state.allFinite());
  EXPECT_GT(r.state(0), 1e6);
  EXPECT_TRUE(r.step_size_collapsed);
  EXPECT_LT(std::abs(r.last_step_size), 1e-12);
  EXPECT_NE(r.message.find("step size collapsed"), std::string::npos) << r.message;
  EXPECT_TRUE(r.flag_name == "CV_CONV_FAILURE" || r.flag_name == "CV_ERR_FAILURE" ||
              r.flag_name == "CV_TOO_MUCH_WORK")
      << r.flag_name;
}

TEST(CvodeFailure, TrajectoryStopsAtTheFailingInterval) {
  CvodeIntegrator integrator(1, 0, squareRhs());
  const auto r = integrator.integrateTrajectory(Eigen::VectorXd::Constant(1, 2.0),
                                                {0.0, 0.2, 0.4, 0.6, 0.8}, Eigen::MatrixXd(0, 4));
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.completed_intervals, 2);
  ASSERT_EQ(r.states.cols(), 3);  // only the states actually reached
  // Relative accuracy degrades like 1 / (1 - 2t) towards the singularity, hence 5e-8.
  EXPECT_NEAR(r.states(0, 1) / (2.0 / (1.0 - 0.4)), 1.0, 5e-8);
  EXPECT_NEAR(r.states(0, 2) / (2.0 / (1.0 - 0.8)), 1.0, 5e-8);
  EXPECT_TRUE(r.states.allFinite());
}

TEST(CvodeFailure, NanRhsIsReportedWithTheRhsFlag) {
  auto nan_rhs = [](double, const Eigen::VectorXd&, const Eigen::VectorXd&,
                    Eigen::Ref<Eigen::VectorXd> xdot) {
    xdot.setConstant(std::numeric_limits<double>::quiet_NaN());
  };
  CvodeIntegrator integrator(2, 0, nan_rhs);
  const auto r = integrator.integrate(Eigen::Vector2d(1.0, 2.0), Eigen::VectorXd(0), 0.0, 1.0);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.flag_name, "CV_FIRST_RHSFUNC_ERR");
  EXPECT_NE(r.message.find("non-finite"), std::string::npos) << r.message;
  EXPECT_TRUE(r.state.allFinite());
  EXPECT_EQ(r.state, Eigen::Vector2d(1.0, 2.0));
}

TEST(CvodeFailure, RhsThatTurnsNanLaterIsReported) {
  // Defined only for t < 0.3: CVODE retries ever smaller steps up to t = 0.3 and then runs out
  // of steps (a small step budget keeps the test fast); the creep is a step-size collapse.
  auto rhs = [](double t, const Eigen::VectorXd& x, const Eigen::VectorXd&,
                Eigen::Ref<Eigen::VectorXd> xdot) {
    xdot(0) = t < 0.3 ? -x(0) : std::numeric_limits<double>::quiet_NaN();
  };
  CvodeOptions options;
  options.max_steps = 2000;
  CvodeIntegrator integrator(1, 0, rhs, options);
  const auto r =
      integrator.integrate(Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd(0), 0.0, 1.0);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.flag_name, "CV_TOO_MUCH_WORK");
  EXPECT_TRUE(r.step_size_collapsed);
  EXPECT_NE(r.message.find(r.flag_name), std::string::npos);
  EXPECT_NE(r.message.find("non-finite"), std::string::npos) << r.message;
  EXPECT_LT(r.time_reached, 0.3 + 1e-12);
  EXPECT_NEAR(r.state(0), std::exp(-r.time_reached), 1e-8);
}

TEST(CvodeFailure, ThrowingRhsIsCaughtAndItsMessageReported) {
  auto rhs = [](double, const Eigen::VectorXd&, const Eigen::VectorXd&,
                Eigen::Ref<Eigen::VectorXd>) { throw std::runtime_error("model exploded"); };
  CvodeIntegrator integrator(1, 0, rhs);
  const auto r = integrator.integrate(Eigen::VectorXd::Zero(1), Eigen::VectorXd(0), 0.0, 1.0);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.flag_name, "CV_RHSFUNC_FAIL");
  EXPECT_NE(r.message.find("model exploded"), std::string::npos) << r.message;
}

TEST(CvodeFailure, StepLimitGivesTooMuchWork) {
  CvodeOptions options;
  options.max_steps = 20;
  auto rhs = [](double, const Eigen::VectorXd& x, const Eigen::VectorXd&,
                Eigen::Ref<Eigen::VectorXd> xdot) {
    xdot(0) = x(1);
    xdot(1) = -100.0 * x(0);
  };
  CvodeIntegrator integrator(2, 0, rhs, options);
  const auto r = integrator.integrate(Eigen::Vector2d(1.0, 0.0), Eigen::VectorXd(0), 0.0, 50.0);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.flag_name, "CV_TOO_MUCH_WORK");
  EXPECT_EQ(r.stats.steps, 20);
  EXPECT_GT(r.time_reached, 0.0);
  EXPECT_LT(r.time_reached, 50.0);
  EXPECT_FALSE(r.step_size_collapsed);
}

TEST(CvodeFailure, BadArgumentsThrowWithClearMessages) {
  CvodeIntegrator integrator(2, 1,
                             [](double, const Eigen::VectorXd&, const Eigen::VectorXd&,
                                Eigen::Ref<Eigen::VectorXd> xdot) { xdot.setZero(); });
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(1);
  auto expectThrowMentioning = [](auto&& call, const std::string& word) {
    try {
      call();
      ADD_FAILURE() << "expected std::invalid_argument mentioning " << word;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  expectThrowMentioning([&] { integrator.integrate(Eigen::VectorXd::Zero(3), u, 0, 1); },
                        "initial state");
  expectThrowMentioning([&] { integrator.integrate(Eigen::Vector2d(NAN, 0), u, 0, 1); },
                        "not finite");
  expectThrowMentioning([&] { integrator.integrate(Eigen::VectorXd::Zero(2), u, 1, 1); },
                        "t0 < t1");
  expectThrowMentioning(
      [&] { integrator.integrate(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2), 0, 1); },
      "input");
  expectThrowMentioning(
      [&] {
        integrator.integrateTrajectory(Eigen::VectorXd::Zero(2), {0.0, 0.5, 0.5},
                                       Eigen::MatrixXd::Zero(1, 2));
      },
      "strictly increasing");
  expectThrowMentioning(
      [&] {
        integrator.integrateTrajectory(Eigen::VectorXd::Zero(2), {0.0, 0.5, 1.0},
                                       Eigen::MatrixXd::Zero(1, 3));
      },
      "one column per grid interval");
  expectThrowMentioning([&] { CvodeIntegrator(0, 0, squareRhs()); }, "state size");
  expectThrowMentioning([&] { CvodeIntegrator(1, 0, OdeRhs{}); }, "rhs");
  CvodeOptions bad;
  bad.relative_tolerance = -1.0;
  expectThrowMentioning([&] { CvodeIntegrator(1, 0, squareRhs(), bad); }, "tolerances");
  SparsityCsc wrong{3, 3, {0, 1, 2, 3}, {0, 1, 2}};
  expectThrowMentioning(
      [&] {
        integrator.setSparseJacobian(wrong, [](double, const auto&, const auto&, double*) {});
      },
      "state size is 2");
}

}  // namespace
}  // namespace loong::reference
