// MpccSolver with target flags (what `loong bench --airframe F --native` runs): the
// -march=native build is a shared object under a name of its own, and it
// converges to the same KKT point of the MPCC NLP (FMA contraction and AVX-512 change the
// rounding, not the solution).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "loong_default_solver.h"
#include "solver/mpcc_solver.hpp"

namespace {

using loong::solver::MpccSolver;
using loong::solver::SolverStatus;

struct Converged {
  SolverStatus status;
  double cost, kkt_stat, kkt_eq, kkt_ineq, kkt_comp, theta_end;
};

// SQP to convergence from hover at 1.5 m on the straight path along +y.
Converged solve_straight(MpccSolver& s) {
  const auto& I = s.iface();
  std::vector<double> x0(s.x(0).begin(), s.x(0).end());
  x0[I.idx_p + 2] = 1.5;
  EXPECT_EQ(s.reset(x0), SolverStatus::kSolved);
  EXPECT_EQ(s.set_x0(x0), SolverStatus::kSolved);
  std::vector<double> p(s.np(), 0.0);
  for (int k = 0; k <= s.horizon(); ++k) {
    const double th = s.x(k)[I.idx_theta];
    p[I.par_theta_hat] = th;
    p[I.par_path_point + 0] = 0.0;
    p[I.par_path_point + 1] = th;
    p[I.par_path_point + 2] = 1.5;
    p[I.par_tangent + 0] = 0.0;
    p[I.par_tangent + 1] = 1.0;
    p[I.par_tangent + 2] = 0.0;
    EXPECT_EQ(s.set_params(k, p), SolverStatus::kSolved);
  }
  s.options().kkt_tol = 1e-8;
  s.options().qp_tol = 1e-10;
  s.options().qp_max_iter = 60;
  const SolverStatus st = s.solve(60);
  const auto& t = s.stats();
  return {st, t.cost, t.kkt_stat, t.kkt_eq, t.kkt_ineq, t.kkt_comp, s.x(s.horizon())[I.idx_theta]};
}

TEST(MpccSolverArch, NativeBuildIsSeparateAndConvergesToTheBaselineKktPoint) {
  // The checked-in generated solver: linked into this test as the project builds it (baseline
  // ISA) and compiled at run time with -march=native.
  const std::filesystem::path gen = LOONG_SOURCE_DIR "/generated/loong_default";
  const std::filesystem::path dir =
      std::filesystem::path(LOONG_BINARY_DIR) / "test-solvers" / "arch";
  std::filesystem::remove_all(dir);
  MpccSolver base(loong_default_interface());
  MpccSolver native = MpccSolver::from_generated_dir(gen, "loong_default", dir, "-march=native");
  // One object, named by the hash of the sources and the flags (jit/compile_cache.hpp), whose
  // manifest records the native flags: a baseline object would have another name and manifest.
  int objects = 0;
  std::string manifest;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    if (f.rfind("loong_default_solver-", 0) == 0 && e.path().extension() == ".so") {
      ++objects;
      std::ifstream in(e.path().string() + ".manifest");
      std::getline(in, manifest, '\0');
    }
  }
  EXPECT_EQ(objects, 1);
  EXPECT_NE(manifest.find("-march=native"), std::string::npos) << manifest;

  const Converged b = solve_straight(base);
  const Converged n = solve_straight(native);
  ASSERT_EQ(b.status, SolverStatus::kSolved);
  ASSERT_EQ(n.status, SolverStatus::kSolved);
  EXPECT_LE(n.kkt_stat, 1e-8);
  EXPECT_LE(n.kkt_eq, 1e-8);
  EXPECT_LE(n.kkt_ineq, 1e-8);
  EXPECT_LE(n.kkt_comp, 1e-8);
  EXPECT_NEAR(n.cost, b.cost, 1e-8 * std::max(1.0, std::abs(b.cost)));
  EXPECT_NEAR(n.theta_end, b.theta_end, 1e-6);
}

}  // namespace
