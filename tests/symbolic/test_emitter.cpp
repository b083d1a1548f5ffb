// Emitted C against the interpreter: compiled with the strict flags, loaded, evaluated.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "../support/c_build.hpp"
#include "codegen/c_emitter.hpp"
#include "function_suite.hpp"
#include "symbolic/ad.hpp"
#include "symbolic/eval.hpp"

namespace loong::test {
namespace {

using CFn = int(const double* const*, double* const*, double*);
using SpFn = const int*(int);

// One function per suite case: y, its Jacobian (sparse) and the Hessian of sum (i+1) y_i (lower).
std::vector<sym::Function> suite_functions() {
  std::vector<sym::Function> fs;
  for (const SuiteCase& c : function_suite()) {
    Mat x = Mat::symbols("x", c.n);
    Mat y = c.build(x);
    Expr phi(0.0);
    for (int i = 0; i < y.size(); ++i) phi += static_cast<double>(i + 1) * y[i];
    sym::Function f("suite_" + c.name);
    f.input("x", x)
        .output_dense("y", y)
        .output("J", sym::jacobian(y, x))
        .output_lower("H", sym::hessian(phi, x));
    fs.push_back(f);
  }
  return fs;
}

struct Compiled {
  std::vector<sym::Function> functions = suite_functions();
  std::filesystem::path dir;
  std::unique_ptr<SharedObject> so;
  codegen::CModule module{"suite"};
  Compiled(const std::string& tag, bool work_array) : module("suite_" + tag) {
    dir = scratch_dir("emitter_" + tag);
    for (const auto& f : functions) module.add(f, {work_array});
    module.write(dir);
    so = std::make_unique<SharedObject>(dir / ("suite_" + tag + ".c"),
                                        dir / ("suite_" + tag + ".so"));
  }
};

void compare_with_interpreter(const Compiled& c) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  auto suite = function_suite();
  for (std::size_t k = 0; k < c.functions.size(); ++k) {
    const sym::Function& f = c.functions[k];
    const codegen::CFunctionInfo& info = c.module.functions()[k];
    sym::Interpreter interp(f);
    CFn* fn = c.so->get<CFn>(f.name());
    for (int trial = 0; trial < 4; ++trial) {
      std::vector<double> x = suite[k].point;
      if (trial > 0)
        for (double& v : x) v += jitter(rng);
      auto expect = interp({x});
      std::vector<std::vector<double>> got(f.outputs().size());
      std::vector<double*> outs;
      for (std::size_t o = 0; o < got.size(); ++o) {
        got[o].assign(static_cast<std::size_t>(f.outputs()[o].sparsity.nnz()) + 1,
                      -777.0);  // +1: overrun canary
        outs.push_back(got[o].data());
      }
      std::vector<double> work(static_cast<std::size_t>(info.work_size) + 1);
      const double* ins[] = {x.data()};
      ASSERT_EQ(fn(ins, outs.data(), work.data()), 0);
      for (std::size_t o = 0; o < got.size(); ++o) {
        ASSERT_EQ(got[o].back(), -777.0) << f.name() << " wrote past output " << o;
        for (std::size_t j = 0; j < expect[o].size(); ++j) {
          double e = expect[o][j];
          EXPECT_LE(std::fabs(got[o][j] - e), 1e-13 * std::max(1.0, std::fabs(e)))
              << f.name() << " output " << o << "[" << j << "]";
        }
      }
    }
  }
}

TEST(Emitter, CEqualsInterpreterWithLocals) {
  compare_with_interpreter(Compiled("locals", false));
}

TEST(Emitter, CEqualsInterpreterWithWorkArray) {
  Compiled c("work", true);
  int max_work = 0;
  for (const auto& info : c.module.functions()) {
    max_work = std::max(max_work, info.work_size);
    EXPECT_LE(info.work_size, std::max(1, info.temporaries)) << info.name;  // slots are reused
  }
  EXPECT_GT(max_work, 0);
  compare_with_interpreter(c);
}

TEST(Emitter, SparsityArraysMatchTheDeclaredPatterns) {
  Compiled c("sparsity", false);
  for (std::size_t k = 0; k < c.functions.size(); ++k) {
    const auto& f = c.functions[k];
    SpFn* sp = c.so->get<SpFn>(f.name() + "_sparsity_out");
    for (std::size_t o = 0; o < f.outputs().size(); ++o) {
      const sym::Sparsity& s = f.outputs()[o].sparsity;
      const int* p = sp(static_cast<int>(o));
      ASSERT_NE(p, nullptr);
      ASSERT_EQ(p[0], s.rows);
      ASSERT_EQ(p[1], s.cols);
      for (int j = 0; j <= s.cols; ++j) EXPECT_EQ(p[2 + j], s.colptr[j]);
      for (int n = 0; n < s.nnz(); ++n) EXPECT_EQ(p[3 + s.cols + n], s.rowind[n]);
    }
    EXPECT_EQ(sp(static_cast<int>(f.outputs().size())), nullptr);
  }
}

// True if `nm -u` output names malloc, calloc, realloc or free.
bool has_heap_symbol(const std::string& nm_output) {
  std::istringstream in(nm_output);
  std::string kind, name;
  while (in >> kind >> name)
    if (name == "malloc" || name == "calloc" || name == "realloc" || name == "free") return true;
  return false;
}

TEST(Emitter, CompilesAsStrictC99AndAsCxxWithoutHeapSymbols) {
  auto dir = scratch_dir("emitter_strict");
  codegen::CModule m("strict");
  for (const auto& f : suite_functions()) m.add(f);
  m.write(dir);
  auto obj = compile_object(kStrictC, dir / "strict.c", dir / "strict.o");
  compile_object(kStrictCxx, dir / "strict.c", dir / "strict_cxx.o");
  std::string undefined = undefined_symbols(obj);
  EXPECT_FALSE(has_heap_symbol(undefined)) << undefined;
  // Only libm functions are needed: no stdio, no globals of anyone else.
  for (const std::string& line : {std::string("printf"), std::string("memcpy")})
    EXPECT_EQ(undefined.find(line), std::string::npos);
  std::string text = m.source();
  EXPECT_EQ(text.find("malloc"), std::string::npos);
  EXPECT_EQ(text.find("static double"), std::string::npos);  // no mutable statics
}

TEST(Emitter, OutputsMayAliasInputs) {
  Mat x = Mat::symbols("x", 2);
  sym::Function f("swap_scale");
  f.input("x", x).output_dense("y", Mat{2.0 * x[1], 3.0 * x[0]});
  codegen::CModule m("alias");
  m.add(f);
  auto dir = scratch_dir("emitter_alias");
  m.write(dir);
  SharedObject so(dir / "alias.c", dir / "alias.so");
  double v[2] = {1.0, 5.0};
  const double* in[] = {v};
  double* out[] = {v};
  so.get<CFn>("swap_scale")(in, out, nullptr);
  EXPECT_EQ(v[0], 10.0);
  EXPECT_EQ(v[1], 3.0);
}

TEST(Emitter, NullOutputIsSkipped) {
  Mat x = Mat::symbols("x", 1);
  sym::Function f("two_outputs");
  f.input("x", x).output_dense("a", Mat{x[0] * x[0]}).output_dense("b", Mat{x[0] + 1.0});
  codegen::CModule m("nullout");
  m.add(f);
  auto dir = scratch_dir("emitter_nullout");
  m.write(dir);
  SharedObject so(dir / "nullout.c", dir / "nullout.so");
  double v = 3.0, b = 0.0;
  const double* in[] = {&v};
  double* out[] = {nullptr, &b};
  so.get<CFn>("two_outputs")(in, out, nullptr);
  EXPECT_EQ(b, 4.0);
}

TEST(Emitter, RejectsBadNamesAndForeignSymbols) {
  Mat x = Mat::symbols("x", 1);
  Expr stray = Expr::symbol("stray");
  sym::Function f("uses_stray");
  f.input("x", x).output_dense("y", Mat{x[0] + stray});
  codegen::CModule m("bad");
  EXPECT_THROW(m.add(f), sym::SymbolicError);
  EXPECT_THROW(codegen::CModule("not an identifier"), sym::SymbolicError);
  sym::Function g("9bad");
  g.input("x", x).output_dense("y", x);
  EXPECT_THROW(m.add(g), sym::SymbolicError);
  sym::Function h("atan2");
  h.input("x", x).output_dense("y", x);
  EXPECT_THROW(m.add(h), sym::SymbolicError);
}

TEST(Emitter, LiteralsReadBackExactly) {
  for (double v : {0.1, -2.5, 1e-300, 3.0, 6.02214076e23, -0.0, 1.0 / 3.0}) {
    std::string s = codegen::c_literal(v);
    std::string digits = s;
    digits.erase(std::remove(digits.begin(), digits.end(), '('), digits.end());
    digits.erase(std::remove(digits.begin(), digits.end(), ')'), digits.end());
    EXPECT_EQ(std::stod(digits), v) << s;
    EXPECT_NE(s.find_first_of(".e"), std::string::npos) << s;  // a double literal, never an int
  }
  EXPECT_THROW(codegen::c_literal(std::nan("")), sym::SymbolicError);
}

}  // namespace
}  // namespace loong::test
