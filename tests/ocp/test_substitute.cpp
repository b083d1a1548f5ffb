// substitute(): against direct construction with the replacement expressions, and analytic cases.
#include "symbolic/substitute.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ocp_test_util.hpp"

namespace loong::ocp {
namespace {

using sym::Expr;
using sym::Mat;
using test::bind;
using test::eval;
using test::operator+;

TEST(Substitute, AnalyticScalarCases) {
  Expr x = Expr::symbol("x"), y = Expr::symbol("y");
  Mat e{x * y + sym::sin(x), sym::pow(x, 3) / y, sym::if_else(sym::lt(x, y), x, y)};
  Mat out = substitute(e, Mat{x}, Mat{2.0 * y + 1.0});
  const double yv = 0.7, xv = 2.0 * yv + 1.0;
  Eigen::VectorXd v = eval(out, {{y, yv}});
  EXPECT_NEAR(v[0], xv * yv + std::sin(xv), 1e-15);
  EXPECT_NEAR(v[1], xv * xv * xv / yv, 1e-14);
  EXPECT_EQ(v[2], yv);  // x = 2.4 > y
  // Replacing by a constant folds the whole graph.
  Mat folded = substitute(Mat{x * x + 3.0}, Mat{x}, Mat{Expr(2.0)});
  ASSERT_TRUE(folded[0].is_const());
  EXPECT_EQ(folded[0].value(), 7.0);
  // Expressions without the symbol come back as the same nodes.
  Mat untouched = substitute(Mat{sym::cos(y)}, Mat{x}, Mat{y});
  EXPECT_EQ(untouched[0], sym::cos(y));
}

TEST(Substitute, QuadrotorMatchesDirectConstruction) {
  auto par = models::QuadrotorParams::paper_default();
  Mat x = Mat::symbols("xs", par.nx()), u = Mat::symbols("us", par.nu());
  Mat z = Mat::symbols("z", par.nx());
  // Replacement: x = 0.5 z + cos(z) elementwise (non-trivial expressions, not symbols).
  Mat repl(par.nx(), 1);
  for (int i = 0; i < par.nx(); ++i) repl[i] = 0.5 * z[i] + sym::cos(z[i]) * 0.1;
  Mat via_sub = substitute(models::build_quadrotor(par, x, u).xdot, x, repl);
  // Direct: evaluate the model at the numeric value of the replacement.
  Eigen::VectorXd zv = Eigen::VectorXd::LinSpaced(par.nx(), 0.3, 2.1);
  Eigen::VectorXd xv = eval(repl, bind(z, zv));
  Eigen::VectorXd uv = test::some_input(par);
  Eigen::VectorXd got = eval(via_sub, bind(z, zv) + bind(u, uv));
  Eigen::VectorXd want = eval(models::build_quadrotor(par, x, u).xdot, bind(x, xv) + bind(u, uv));
  for (int i = 0; i < par.nx(); ++i) {
    EXPECT_NEAR(got[i], want[i], 1e-13 * std::max(1.0, std::abs(want[i]))) << i;
  }
  EXPECT_GT(
      (want - eval(models::build_quadrotor(par, x, u).xdot, bind(x, zv) + bind(u, uv))).norm(),
      1e-3);  // the substitution matters
}

TEST(Substitute, RejectsBadArguments) {
  Expr x = Expr::symbol("x");
  EXPECT_THROW(substitute(Mat{x}, Mat{x, Expr::symbol("y")}, Mat{Expr(1.0)}), sym::SymbolicError);
  EXPECT_THROW(substitute(Mat{x}, Mat{x + 1.0}, Mat{Expr(1.0)}), sym::SymbolicError);
  EXPECT_THROW(substitute(Mat{x}, Mat{x, x}, Mat{Expr(1.0), Expr(2.0)}), sym::SymbolicError);
}

}  // namespace
}  // namespace loong::ocp
