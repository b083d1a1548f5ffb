// The expression DAG: hash-consing, constant folding, algebraic identities, clear errors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "symbolic/eval.hpp"
#include "symbolic/function.hpp"

namespace loong::sym {
namespace {

// Expects `f` to throw SymbolicError whose message contains `needle`.
template <class F>
void expect_error(F f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no exception, expected one mentioning '" << needle << "'";
  } catch (const SymbolicError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(HashConsing, EqualExpressionsAreOneNode) {
  Expr x = Expr::symbol("x"), y = Expr::symbol("y");
  EXPECT_EQ((x * y).id(), (y * x).id());
  EXPECT_EQ((x + y).id(), (y + x).id());
  EXPECT_EQ(sin(x * y + 1.0).id(), sin(y * x + 1.0).id());
  EXPECT_NE((x - y).id(), (y - x).id());
  std::size_t before = pool_size();
  Expr again = sin(x * y + 1.0);
  (void)again;
  EXPECT_EQ(pool_size(), before);  // nothing new was created
}

TEST(Symbols, AreDistinctEvenWithOneName) {
  Expr a = Expr::symbol("s"), b = Expr::symbol("s");
  EXPECT_NE(a.id(), b.id());
}

TEST(Simplification, Identities) {
  Expr x = Expr::symbol("x");
  EXPECT_TRUE((x * 0.0).is_const(0.0));
  EXPECT_TRUE((0.0 * x).is_const(0.0));
  EXPECT_EQ(x * 1.0, x);
  EXPECT_EQ(x + 0.0, x);
  EXPECT_EQ(0.0 + x, x);
  EXPECT_TRUE((x - x).is_const(0.0));
  EXPECT_EQ(x - 0.0, x);
  EXPECT_EQ(-(-x), x);
  EXPECT_TRUE((x / x).is_const(1.0));
  EXPECT_EQ(x / 1.0, x);
  EXPECT_TRUE((0.0 / x).is_const(0.0));
  EXPECT_EQ(pow(x, 1), x);
  EXPECT_TRUE(pow(x, 0).is_const(1.0));
  EXPECT_EQ(log(exp(x)), x);
  EXPECT_EQ(min(x, x), x);
  EXPECT_EQ(if_else(Expr(1.0), x, Expr(2.0)), x);
  EXPECT_EQ(if_else(lt(x, 1.0), x, x), x);
}

TEST(ConstantFolding, FoldsEveryOperation) {
  EXPECT_DOUBLE_EQ((Expr(2.0) + Expr(3.0)).value(), 5.0);
  EXPECT_DOUBLE_EQ((Expr(2.0) * Expr(3.0) - Expr(1.0)).value(), 5.0);
  EXPECT_DOUBLE_EQ((Expr(1.0) / Expr(4.0)).value(), 0.25);
  EXPECT_DOUBLE_EQ(sqrt(Expr(9.0)).value(), 3.0);
  EXPECT_DOUBLE_EQ(sin(Expr(0.5)).value(), std::sin(0.5));
  EXPECT_DOUBLE_EQ(cos(Expr(0.5)).value(), std::cos(0.5));
  EXPECT_DOUBLE_EQ(tan(Expr(0.5)).value(), std::tan(0.5));
  EXPECT_DOUBLE_EQ(atan2(Expr(1.0), Expr(-1.0)).value(), std::atan2(1.0, -1.0));
  EXPECT_DOUBLE_EQ(exp(Expr(1.0)).value(), std::exp(1.0));
  EXPECT_DOUBLE_EQ(log(Expr(2.0)).value(), std::log(2.0));
  EXPECT_DOUBLE_EQ(pow(Expr(2.0), 10).value(), 1024.0);
  EXPECT_DOUBLE_EQ(pow(Expr(2.0), Expr(0.5)).value(), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(pow(Expr(2.0), Expr(1.5)).value(), std::pow(2.0, 1.5));
  EXPECT_DOUBLE_EQ(abs(Expr(-3.0)).value(), 3.0);
  EXPECT_DOUBLE_EQ(min(Expr(-3.0), Expr(2.0)).value(), -3.0);
  EXPECT_DOUBLE_EQ(max(Expr(-3.0), Expr(2.0)).value(), 2.0);
  EXPECT_DOUBLE_EQ(lt(Expr(1.0), Expr(2.0)).value(), 1.0);
  EXPECT_DOUBLE_EQ(ge(Expr(1.0), Expr(2.0)).value(), 0.0);
  EXPECT_DOUBLE_EQ(eq(Expr(2.0), Expr(2.0)).value(), 1.0);
}

TEST(Interpreter, EvaluatesEveryOperation) {
  Expr x = Expr::symbol("x"), y = Expr::symbol("y");
  std::vector<std::pair<Expr, double>> b{{x, 0.7}, {y, -1.9}};
  EXPECT_DOUBLE_EQ(evaluate(x * y + sin(x) / cos(y), b),
                   0.7 * -1.9 + std::sin(0.7) / std::cos(-1.9));
  EXPECT_DOUBLE_EQ(evaluate(atan2(y, x) + exp(x) - log(x), b),
                   std::atan2(-1.9, 0.7) + std::exp(0.7) - std::log(0.7));
  EXPECT_DOUBLE_EQ(evaluate(pow(x, 3) + pow(x, y) + abs(y), b),
                   0.7 * 0.7 * 0.7 + std::pow(0.7, -1.9) + 1.9);
  EXPECT_DOUBLE_EQ(evaluate(min(x, y) * max(x, y), b), -1.9 * 0.7);
  EXPECT_DOUBLE_EQ(evaluate(if_else(gt(x, y), tan(x), sqrt(x)), b), std::tan(0.7));
  EXPECT_DOUBLE_EQ(evaluate(if_else(lt(x, y), tan(x), sqrt(x)), b), std::sqrt(0.7));
  expect_error([&] { evaluate(x + y, {{x, 1.0}}); }, "symbol 'y' has no value");
}

TEST(BadInput, NaNConstantIsRejected) {
  expect_error([] { Expr(std::numeric_limits<double>::quiet_NaN()); }, "constant");
  expect_error([] { Expr(std::numeric_limits<double>::infinity()); }, "constant");
}

TEST(BadInput, DivisionByConstantZeroNamesTheOperation) {
  Expr x = Expr::symbol("x");
  expect_error([&] { (void)(x / 0.0); }, "division");
  expect_error([&] { (void)(x / (x - x)); }, "division");
  expect_error([] { (void)(Expr(1.0) / Expr(0.0)); }, "division");
}

TEST(BadInput, FoldsThatWouldBeNaNNameTheOperation) {
  expect_error([] { (void)log(Expr(-1.0)); }, "log");
  expect_error([] { (void)sqrt(Expr(-4.0)); }, "sqrt");
  expect_error([] { (void)pow(Expr(0.0), -1); }, "integer power");
  expect_error([] { (void)exp(Expr(1000.0)); }, "exp");
}

TEST(BadInput, MismatchedDimensionsNameTheOperation) {
  Mat a = Mat::symbols("a", 3, 2), b = Mat::symbols("b", 3, 1);
  expect_error([&] { (void)(a * a); }, "matrix product");
  expect_error([&] { (void)(a + b); }, "matrix addition");
  expect_error([&] { (void)(a - b); }, "matrix subtraction");
  expect_error([&] { (void)dot(a, b); }, "dot");
  expect_error([&] { (void)cross(b, Mat::symbols("c", 2)); }, "cross");
  expect_error([&] { (void)quat_mul(b, b); }, "quat_mul");
  expect_error([&] { (void)vcat({a, b}); }, "vcat");
  expect_error([&] { (void)a(3, 0); }, "index");
  expect_error([&] { (void)a.block(2, 0, 2, 2); }, "block");
}

TEST(BadInput, FunctionInputsMustBeDistinctSymbols) {
  Mat x = Mat::symbols("x", 2);
  Function f("f");
  f.input("x", x);
  expect_error([&] { f.input("y", x); }, "used twice");
  expect_error([&] { Function("g").input("x", Mat{x[0] + 1.0}); }, "not a symbol");
  expect_error([&] { f.output("x", x); }, "repeats a name");
}

TEST(Sparsity, OfMatrixSkipsConstantZeros) {
  Expr x = Expr::symbol("x");
  Mat m(2, 2);
  m(0, 0) = x;
  m(1, 1) = 2.0;
  Sparsity s = Sparsity::of(m);
  EXPECT_EQ(s.nnz(), 2);
  EXPECT_TRUE(s.has(0, 0));
  EXPECT_TRUE(s.has(1, 1));
  EXPECT_FALSE(s.has(0, 1));
  EXPECT_EQ(s.colptr, (std::vector<int>{0, 1, 2}));
}

TEST(DeepExpressions, ThousandsOfLevelsDoNotOverflowTheStack) {
  Expr x = Expr::symbol("x"), s = x;
  for (int i = 0; i < 200000; ++i) s = s * 0.999999 + x;
  auto nodes = reachable({s});
  EXPECT_GT(nodes.size(), 200000u);
  double v = evaluate(s, {{x, 1e-6}});
  EXPECT_TRUE(std::isfinite(v));
}

}  // namespace
}  // namespace loong::sym
