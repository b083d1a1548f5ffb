// Ipopt outcomes other than success reach the caller as a status plus Ipopt's text; invalid
// problem descriptions throw before Ipopt is started.

#include <gtest/gtest.h>

#include <stdexcept>

#include "reference/ipopt_nlp.hpp"
#include "test_nlp_problems.hpp"

namespace loong::reference {
namespace {

TEST(IpoptFailure, IterationCapReportsMaxIterStatus) {
  IpoptOptions options;
  options.max_iterations = 3;  // Rosenbrock from (-1.2, 1) needs ~20
  const IpoptResult r = solveWithIpopt(test::rosenbrock(), options);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.status, IpoptStatus::kMaximumIterationsExceeded);
  EXPECT_EQ(r.status_text, "Maximum Number of Iterations Exceeded.");
  EXPECT_EQ(r.iterations, 3);
  EXPECT_TRUE(r.x.allFinite());
  EXPECT_GT((r.x - Eigen::Vector2d(1.0, 1.0)).norm(), 1e-3);  // really not converged
}

TEST(IpoptFailure, InfeasibleConstraintsAreDetected) {
  // x1 + x2 >= 2 but x1^2 + x2^2 <= 1: on the unit disc x1 + x2 <= sqrt(2).
  NlpProblem p;
  p.n = 2;
  p.m = 2;
  p.x_lower = Eigen::Vector2d::Constant(-kNlpInfinity);
  p.x_upper = Eigen::Vector2d::Constant(kNlpInfinity);
  p.g_lower = Eigen::Vector2d(2.0, -kNlpInfinity);
  p.g_upper = Eigen::Vector2d(kNlpInfinity, 1.0);
  p.x0 = Eigen::Vector2d(0.1, -0.2);
  p.objective = [](const Eigen::VectorXd& x) { return x.squaredNorm(); };
  p.gradient = [](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) { g = 2.0 * x; };
  p.constraints = [](const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> g) {
    g(0) = x.sum();
    g(1) = x.squaredNorm();
  };
  p.jacobian_structure = {{0, 0, 1, 1}, {0, 1, 0, 1}};
  p.jacobian_values = [](const Eigen::VectorXd& x, double* v) {
    v[0] = 1.0;
    v[1] = 1.0;
    v[2] = 2.0 * x(0);
    v[3] = 2.0 * x(1);
  };
  p.hessian_structure = {{0, 1}, {0, 1}};
  p.hessian_values = [](const Eigen::VectorXd&, double sigma, const Eigen::VectorXd& lambda,
                        double* v) {
    v[0] = 2.0 * sigma + 2.0 * lambda(1);
    v[1] = 2.0 * sigma + 2.0 * lambda(1);
  };
  const IpoptResult r = solveWithIpopt(p);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.status, IpoptStatus::kInfeasibleProblemDetected) << r.status_text;
  EXPECT_NE(r.status_text.find("infeasib"), std::string::npos) << r.status_text;
}

TEST(IpoptFailure, ThrowingCallbackIsCaughtAndReported) {
  NlpProblem p = test::hs071(true);
  int calls = 0;
  auto objective = p.objective;
  p.objective = [&calls, objective](const Eigen::VectorXd& x) {
    if (++calls > 3) throw std::runtime_error("objective model unavailable");
    return objective(x);
  };
  const IpoptResult r = solveWithIpopt(p);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.status, IpoptStatus::kCallbackFailed);
  EXPECT_NE(r.callback_error.find("objective model unavailable"), std::string::npos);
  EXPECT_NE(r.status_text.find("objective model unavailable"), std::string::npos);
  EXPECT_TRUE(r.x.allFinite());
  EXPECT_LE(calls, 6);  // stopped promptly instead of retrying forever
}

TEST(IpoptFailure, ConstraintCallbackThrowingAtTheStartIsReported) {
  NlpProblem p = test::hs071(true);
  p.constraints = [](const Eigen::VectorXd&, Eigen::Ref<Eigen::VectorXd>) {
    throw std::out_of_range("table lookup failed");
  };
  const IpoptResult r = solveWithIpopt(p);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.status, IpoptStatus::kCallbackFailed);
  EXPECT_NE(r.callback_error.find("constraints threw: table lookup failed"), std::string::npos)
      << r.callback_error;
  EXPECT_EQ(r.x, p.x0);  // nothing better than the start is known
  EXPECT_EQ(r.iterations, 0);
}

TEST(IpoptFailure, InvalidProblemsThrowNamingTheDefect) {
  auto expectThrowMentioning = [](NlpProblem p, const std::string& word) {
    try {
      solveWithIpopt(p);
      ADD_FAILURE() << "expected std::invalid_argument mentioning " << word;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  NlpProblem p = test::hs071(true);
  p.x0 = Eigen::Vector3d::Ones();
  expectThrowMentioning(p, "x0 has size 3");

  p = test::hs071(true);
  p.hessian_structure.rows[1] = 0;
  p.hessian_structure.cols[1] = 1;
  expectThrowMentioning(p, "above the diagonal");

  p = test::hs071(true);
  p.jacobian_structure.rows[1] = 0;
  p.jacobian_structure.cols[1] = 0;
  expectThrowMentioning(p, "declared twice");

  p = test::hs071(true);
  p.jacobian_structure.rows[0] = 2;
  expectThrowMentioning(p, "out of range");

  p = test::hs071(true);
  p.x_lower(2) = 6.0;
  expectThrowMentioning(p, "bounds crossed at index 2");

  p = test::hs071(true);
  p.constraints = nullptr;
  expectThrowMentioning(p, "constraints callback");

  IpoptOptions bad;
  bad.string_options = {{"no_such_option", "yes"}};
  EXPECT_THROW(solveWithIpopt(test::rosenbrock(), bad), std::invalid_argument);
  IpoptOptions bad_solver;
  bad_solver.linear_solver = "not_a_solver";
  try {
    solveWithIpopt(test::rosenbrock(), bad_solver);
    ADD_FAILURE() << "unknown linear solver accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("linear_solver = not_a_solver"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace loong::reference
