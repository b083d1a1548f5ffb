// Derivatives of the function suite against central finite differences, closed forms, and each
// other (forward vs reverse vs sparse Jacobian); Hessians and Gauss-Newton products.
#include <gtest/gtest.h>

#include <cmath>

#include "function_suite.hpp"
#include "symbolic/ad.hpp"
#include "symbolic/eval.hpp"

namespace loong::test {
namespace {

using Bindings = std::vector<std::pair<Expr, double>>;

Bindings bind_values(const Mat& x, const std::vector<double>& v) {
  Bindings b;
  for (int i = 0; i < x.size(); ++i) b.emplace_back(x[i], v[static_cast<std::size_t>(i)]);
  return b;
}

std::vector<double> eval(const Mat& y, const Mat& x, const std::vector<double>& v) {
  return sym::evaluate(y.elements(), bind_values(x, v));
}

// Central differences, step scaled to the coordinate; returns row-major m x n.
std::vector<double> fd_jacobian(const Mat& y, const Mat& x, std::vector<double> p) {
  const int m = y.size(), n = x.size();
  std::vector<double> J(static_cast<std::size_t>(m) * n);
  for (int j = 0; j < n; ++j) {
    double h = 1e-5 * std::max(1.0, std::fabs(p[j]));
    double x0 = p[j];
    p[j] = x0 + h;
    auto fp = eval(y, x, p);
    p[j] = x0 - h;
    auto fm = eval(y, x, p);
    p[j] = x0;
    for (int i = 0; i < m; ++i) J[static_cast<std::size_t>(i) * n + j] = (fp[i] - fm[i]) / (2 * h);
  }
  return J;
}

// Relative error with unit floor: |a - b| / max(1, |b|).
double rel(double a, double b) {
  return std::fabs(a - b) / std::max(1.0, std::fabs(b));
}

class SuiteTest : public ::testing::TestWithParam<SuiteCase> {};

TEST_P(SuiteTest, JacobianMatchesFiniteDifferencesAndClosedForm) {
  const SuiteCase& c = GetParam();
  Mat x = Mat::symbols("x", c.n);
  Mat y = c.build(x);
  Mat J = sym::jacobian(y, x);
  auto Jv = eval(Mat::column(J.transpose().elements()), x, c.point);  // row-major values
  auto Jfd = fd_jacobian(y, x, c.point);
  ASSERT_EQ(Jv.size(), Jfd.size());
  for (std::size_t k = 0; k < Jv.size(); ++k)
    EXPECT_LE(rel(Jv[k], Jfd[k]), 1e-6) << c.name << " entry " << k;
  if (c.closed_form) {
    auto Jc = c.closed_form(c.point);
    ASSERT_EQ(Jc.size(), Jv.size()) << c.name;
    for (std::size_t k = 0; k < Jv.size(); ++k)
      EXPECT_LE(rel(Jv[k], Jc[k]), 1e-12) << c.name << " entry " << k;
  }
}

TEST_P(SuiteTest, ReverseEqualsForwardEqualsSparseJacobian) {
  const SuiteCase& c = GetParam();
  Mat x = Mat::symbols("x", c.n);
  Mat y = c.build(x);
  const int m = y.size(), n = x.size();
  auto J = eval(Mat::column(sym::jacobian(y, x).elements()), x, c.point);  // column-major
  for (int j = 0; j < n; ++j) {                                            // forward: columns
    Mat e(n, 1);
    e[j] = 1.0;
    auto col = eval(sym::forward(y, x, e), x, c.point);
    for (int i = 0; i < m; ++i)
      EXPECT_LE(rel(col[i], J[static_cast<std::size_t>(j) * m + i]), 1e-12) << c.name;
  }
  for (int i = 0; i < m; ++i) {  // reverse: rows
    Mat e(m, 1);
    e[i] = 1.0;
    auto row = eval(sym::reverse(y, x, e), x, c.point);
    for (int j = 0; j < n; ++j)
      EXPECT_LE(rel(row[j], J[static_cast<std::size_t>(j) * m + i]), 1e-12) << c.name;
  }
}

TEST_P(SuiteTest, HessianOfWeightedSumMatchesDifferencesOfGradient) {
  const SuiteCase& c = GetParam();
  Mat x = Mat::symbols("x", c.n);
  Mat y = c.build(x);
  // A fixed weighting makes every case a scalar: phi = sum_i (i + 1) y_i.
  Expr phi(0.0);
  for (int i = 0; i < y.size(); ++i) phi += static_cast<double>(i + 1) * y[i];
  Mat g = sym::gradient(phi, x);
  Mat H = sym::hessian(phi, x);
  auto Hv = eval(Mat::column(H.transpose().elements()), x, c.point);
  auto Hfd = fd_jacobian(g, x, c.point);
  const int n = c.n;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      std::size_t k = static_cast<std::size_t>(i) * n + j;
      EXPECT_LE(rel(Hv[k], Hfd[k]), 1e-6) << c.name << " H(" << i << "," << j << ")";
      EXPECT_LE(rel(Hv[k], Hv[static_cast<std::size_t>(j) * n + i]), 1e-12)
          << c.name << " symmetry";
    }
}

INSTANTIATE_TEST_SUITE_P(Functions, SuiteTest, ::testing::ValuesIn(function_suite()),
                         [](const auto& info) { return info.param.name; });

TEST(SuiteSize, HasAtLeastTwentyFunctions) {
  EXPECT_GE(function_suite().size(), 20u);
}

TEST(HessianLagrangian, EqualsWeightedSumOfComponentHessians) {
  Mat x = Mat::symbols("x", 3);
  Expr f = sym::exp(x[0]) * x[1] + x[2] * x[2] * x[0];
  Mat g{sym::sin(x[0] * x[1]), x[1] * x[1] * x[2] - sym::log(1.0 + x[0] * x[0])};
  Mat lam = Mat::symbols("lam", 2);
  Expr sigma = Expr::symbol("sigma");
  Mat HL = sym::hessian_lagrangian(f, g, x, sigma, lam);
  std::vector<double> p{0.4, -0.7, 1.3};
  double s = 0.8, l0 = -1.5, l1 = 2.5;
  Bindings b = bind_values(x, p);
  b.emplace_back(lam[0], l0);
  b.emplace_back(lam[1], l1);
  b.emplace_back(sigma, s);
  auto hl = sym::evaluate(HL.elements(), b);
  auto hf = sym::evaluate(sym::hessian(f, x).elements(), b);
  auto h0 = sym::evaluate(sym::hessian(g[0], x).elements(), b);
  auto h1 = sym::evaluate(sym::hessian(g[1], x).elements(), b);
  for (std::size_t k = 0; k < hl.size(); ++k)
    EXPECT_NEAR(hl[k], s * hf[k] + l0 * h0[k] + l1 * h1[k], 1e-12);
}

TEST(GaussNewton, EqualsNumericJTransposeJ) {
  Mat x = Mat::symbols("x", 4);
  Mat r{x[0] - 1.0, 10.0 * (x[1] - x[0] * x[0]), sym::sin(x[2]) * x[3], x[3] * x[3] - x[0]};
  Mat H = sym::gauss_newton(r, x);
  std::vector<double> p{0.3, 0.9, -0.4, 1.7};
  auto J = eval(Mat::column(sym::jacobian(r, x).elements()), x, p);  // column-major 4x4
  auto h = eval(Mat::column(H.elements()), x, p);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double s = 0;
      for (int k = 0; k < 4; ++k)
        s += J[static_cast<std::size_t>(i) * 4 + k] * J[static_cast<std::size_t>(j) * 4 + k];
      EXPECT_NEAR(h[static_cast<std::size_t>(j) * 4 + i], s, 1e-12);
    }
}

TEST(SparseJacobian, StructuralZerosAreConstantZero) {
  Mat x = Mat::symbols("x", 3);
  Mat y{x[0] * x[1], sym::exp(x[2]), 3.0 * x[0]};
  Mat J = sym::jacobian(y, x);
  EXPECT_TRUE(J(0, 2).is_const(0.0));
  EXPECT_TRUE(J(1, 0).is_const(0.0));
  EXPECT_TRUE(J(1, 1).is_const(0.0));
  EXPECT_TRUE(J(2, 0).is_const(3.0));
  EXPECT_TRUE(J(2, 1).is_const(0.0));
  EXPECT_EQ(J(0, 0), x[1]);
}

TEST(SelectDerivative, BranchNotTakenNeverLeaksNaN) {
  Mat x = Mat::symbols("x", 1);
  // sqrt(x) is NaN for x < 0; the derivative must be 0 there, not NaN.
  Expr y = sym::if_else(sym::gt(x[0], 0.0), sym::sqrt(x[0]), 0.0);
  Mat J = sym::jacobian(Mat{y}, x);
  EXPECT_EQ(sym::evaluate(J[0], bind_values(x, {-1.0})), 0.0);
  EXPECT_DOUBLE_EQ(sym::evaluate(J[0], bind_values(x, {4.0})), 0.25);
}

}  // namespace
}  // namespace loong::test
