// The quadrotor model of DESIGN.md: closed-form checks of every block, the paper's torque map,
// the emitted model's sparsity against finite differences, CSE savings, and the checked-in
// generated code against a fresh regeneration.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <set>
#include <random>
#include <sstream>

#include "../support/c_build.hpp"
#include "model_codegen.hpp"
#include "symbolic/eval.hpp"

namespace loong::test {
namespace {

using models::QuadrotorParams;
using Vec = Eigen::VectorXd;
using CFn = int(const double* const*, double* const*, double*);

// x' of the symbolic model, evaluated by the interpreter.
Vec model_rhs(const models::QuadrotorModel& m, const Vec& x, const Vec& u) {
  std::vector<std::pair<sym::Expr, double>> b;
  for (int i = 0; i < m.x.size(); ++i) b.emplace_back(m.x[i], x[i]);
  for (int i = 0; i < m.u.size(); ++i) b.emplace_back(m.u[i], u[i]);
  auto v = sym::evaluate(m.xdot.elements(), b);
  return Eigen::Map<Vec>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// The same dynamics written directly with Eigen, as an independent reference.
Vec reference_rhs(const QuadrotorParams& P, const Vec& x, const Vec& u) {
  Eigen::Quaterniond q(x[3], x[4], x[5], x[6]);
  Eigen::Vector3d v = x.segment<3>(7), w = x.segment<3>(10);
  Eigen::Vector4d f = x.segment<4>(13);
  Eigen::Matrix3d R = q.toRotationMatrix();  // exact for unit q
  Vec xd(19);
  xd.segment<3>(0) = v;
  Eigen::Quaterniond qd = q * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());
  xd.segment<4>(3) = 0.5 * Eigen::Vector4d(qd.w(), qd.x(), qd.y(), qd.z());
  xd.segment<3>(7) = Eigen::Vector3d(0, 0, -P.gravity) +
                     R * Eigen::Vector3d(0, 0, f.sum() / P.mass) -
                     R * P.drag.asDiagonal() * R.transpose() * v;
  Eigen::Vector3d tau = P.torque_map() * f;
  xd.segment<3>(10) = P.inertia.inverse() * (tau - w.cross(P.inertia * w));
  xd.segment<4>(13) = u.segment<4>(0);
  xd[17] = x[18];
  xd[18] = u[4];
  return xd;
}

Vec random_state(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec x(19);
  for (int i = 0; i < 19; ++i) x[i] = n(rng);
  x.segment<4>(3).normalize();
  x.segment<3>(7) *= 8.0;
  x.segment<4>(13) = x.segment<4>(13).cwiseAbs() * 4.0;
  return x;
}

TEST(QuadrotorModel, TorqueMapIsThePapersXQuadFormula) {
  QuadrotorParams P = QuadrotorParams::paper_default();
  const double a = 0.1125 / std::sqrt(2.0), c = 0.02;
  Eigen::Matrix<double, 3, 4> paper;
  paper << a, a, -a, -a,  //
      -a, a, a, -a,       //
      c, -c, c, -c;
  EXPECT_LE((P.torque_map() - paper).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(P.rotors[0].thrust_max * 4 / P.mass, 33.0, 1e-12);  // collective limit 33 m/s^2
}

TEST(QuadrotorModel, HoverIsAnEquilibrium) {
  QuadrotorParams P = QuadrotorParams::paper_default();
  auto m = models::build_quadrotor(P);
  Vec x = Vec::Zero(19), u = Vec::Zero(5);
  x[3] = 1.0;
  x.segment<4>(13).setConstant(P.mass * P.gravity / 4.0);
  Vec xd = model_rhs(m, x, u);
  EXPECT_LE(xd.cwiseAbs().maxCoeff(), 1e-14);
}

TEST(QuadrotorModel, FreeFallAndLevelDrag) {
  QuadrotorParams P = QuadrotorParams::paper_default();
  auto m = models::build_quadrotor(P);
  Vec x = Vec::Zero(19), u = Vec::Zero(5);
  x[3] = 1.0;
  x[7] = 10.0;  // 10 m/s forward, level, no thrust
  Vec xd = model_rhs(m, x, u);
  EXPECT_NEAR(xd[7], -0.3 * 10.0, 1e-14);
  EXPECT_NEAR(xd[9], -9.81, 1e-14);
  EXPECT_NEAR(xd[0], 10.0, 0.0);
}

TEST(QuadrotorModel, MatchesIndependentEigenReferenceAtRandomStates) {
  QuadrotorParams P = QuadrotorParams::paper_default();
  auto m = models::build_quadrotor(P);
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int t = 0; t < 50; ++t) {
    Vec x = random_state(rng), u(5);
    for (int i = 0; i < 5; ++i) u[i] = 10 * n(rng);
    Vec a = model_rhs(m, x, u), b = reference_rhs(P, x, u);
    EXPECT_LE((a - b).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, b.cwiseAbs().maxCoeff()));
  }
}

TEST(QuadrotorModel, CommonSubexpressionsHalveTheJacobian) {
  ModelCodegenResult r = generate_model_code(QuadrotorParams::paper_default());
  const auto& fs = r.module.functions();
  auto jac = std::find_if(fs.begin(), fs.end(),
                          [](const auto& f) { return f.name == "loong_default_jac_x"; });
  ASSERT_NE(jac, fs.end());
  std::cout << "jac_x operations: " << jac->ops.shared << " shared, " << jac->ops.tree
            << " without sharing\n";
  EXPECT_LE(static_cast<double>(jac->ops.shared), 0.5 * jac->ops.tree);
  EXPECT_GT(jac->ops.shared, 0);
}

TEST(QuadrotorModel, EmittedSparsityEqualsNumericallyObservedOne) {
  QuadrotorParams P = QuadrotorParams::paper_default();
  ModelCodegenResult r = generate_model_code(P);
  auto dir = scratch_dir("quadrotor_sparsity");
  r.module.write(dir);
  SharedObject so(dir / "loong_default_model.c", dir / "loong_default_model.so");
  CFn* f = so.get<CFn>("loong_default_f");
  CFn* fj = so.get<CFn>("loong_default_f_jac");
  const auto& info = r.module.functions()[3];
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  // Observed pattern: union over random points of entries whose central difference is nonzero.
  Eigen::MatrixXi seen_A = Eigen::MatrixXi::Zero(19, 19), seen_B = Eigen::MatrixXi::Zero(19, 5);
  for (int t = 0; t < 5; ++t) {
    Vec x = random_state(rng), u(5);
    for (int i = 0; i < 5; ++i) u[i] = n(rng);
    auto eval = [&](const Vec& xx, const Vec& uu) {
      Vec out(19);
      const double* in[] = {xx.data(), uu.data()};
      double* o[] = {out.data()};
      f(in, o, nullptr);
      return out;
    };
    for (int j = 0; j < 24; ++j) {
      Vec xp = x, xm = x, up = u, um = u;
      const double h = 1e-6;
      if (j < 19) {
        xp[j] += h;
        xm[j] -= h;
      } else {
        up[j - 19] += h;
        um[j - 19] -= h;
      }
      Vec d = (eval(xp, up) - eval(xm, um)) / (2 * h);
      for (int i = 0; i < 19; ++i) {
        if (std::fabs(d[i]) > 1e-9) (j < 19 ? seen_A(i, j) : seen_B(i, j - 19)) = 1;
      }
    }
    // And the emitted Jacobian values agree with the differences (relative 1e-6).
    std::vector<double> xdot(19), A(static_cast<std::size_t>(info.output_sparsity[1].nnz())),
        B(static_cast<std::size_t>(info.output_sparsity[2].nnz()));
    const double* in[] = {x.data(), u.data()};
    double* o[] = {xdot.data(), A.data(), B.data()};
    fj(in, o, nullptr);
    const auto& sA = info.output_sparsity[1];
    for (int j = 0; j < 19; ++j) {
      Vec xp = x, xm = x;
      xp[j] += 1e-6;
      xm[j] -= 1e-6;
      Vec d = (eval(xp, u) - eval(xm, u)) / 2e-6;
      for (int k = sA.colptr[j]; k < sA.colptr[j + 1]; ++k) {
        EXPECT_LE(std::fabs(A[static_cast<std::size_t>(k)] - d[sA.rowind[k]]),
                  1e-6 * std::max(1.0, std::fabs(d[sA.rowind[k]])));
      }
    }
  }
  const auto& sA = info.output_sparsity[1];
  const auto& sB = info.output_sparsity[2];
  for (int i = 0; i < 19; ++i) {
    for (int j = 0; j < 19; ++j)
      EXPECT_EQ(sA.has(i, j), seen_A(i, j) == 1) << "A(" << i << "," << j << ")";
    for (int j = 0; j < 5; ++j)
      EXPECT_EQ(sB.has(i, j), seen_B(i, j) == 1) << "B(" << i << "," << j << ")";
  }
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Every checked-in generated folder (generated/<name>/, one per airframe listed here) must be
// exactly what `loong generate` writes now: same set of files, same bytes.
void expect_folder_matches_fresh_generation(const std::string& airframe, const std::string& name) {
  auto dir = scratch_dir("regenerate_" + name);
  run_capture(std::string(LOONG_CLI) + " generate --airframe " + LOONG_SOURCE_DIR + "/airframes/" +
              airframe + " --out " + dir.string());
  auto checked_in = std::filesystem::path(LOONG_SOURCE_DIR) / "generated" / name;
  std::set<std::string> fresh_files, kept_files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    fresh_files.insert(e.path().filename().string());
  }
  for (const auto& e : std::filesystem::directory_iterator(checked_in)) {
    kept_files.insert(e.path().filename().string());
  }
  EXPECT_EQ(fresh_files, kept_files) << "file set of generated/" << name;
  EXPECT_GE(fresh_files.size(), 15u);
  for (const auto& f : fresh_files) {
    EXPECT_TRUE(slurp(dir / f) == slurp(checked_in / f))
        << name << "/" << f
        << " differs from a fresh `loong generate`: run `cmake --build BUILD --target regenerate`";
  }
}

TEST(GeneratedCode, CheckedInDefaultSolverEqualsAFreshRegeneration) {
  expect_folder_matches_fresh_generation("default.yaml", "loong_default");
}

TEST(GeneratedCode, CheckedInRacerSolverEqualsAFreshRegeneration) {
  expect_folder_matches_fresh_generation("racer_5inch.yaml", "racer_5inch");
}

}  // namespace
}  // namespace loong::test
