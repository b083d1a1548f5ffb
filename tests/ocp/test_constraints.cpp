// General stage constraints of the OCP description (ocp_problem.hpp, constraint_functions.hpp):
// the airframe's optional keys become the rows their closed forms say; the emitted h, C = dh/dx,
// D = dh/du and the Hessian of mu'h match central finite differences of the interpreted h and
// Jacobians; the z-column pattern is the structural one; bad descriptions are rejected naming
// the constraint and the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "ocp/constraint_functions.hpp"
#include "ocp/quadrotor_mpcc.hpp"
#include "symbolic/eval.hpp"

namespace loong::ocp {
namespace {

constexpr double kPi = 3.14159265358979323846;

airframe::Airframe constrained_airframe() {
  airframe::Airframe af = airframe::Airframe::paper_default();
  af.limits.has_collective_thrust = true;
  af.limits.collective_thrust_min = 2.0;
  af.limits.collective_thrust_max = 30.0;
  af.limits.has_tilt_max = true;
  af.limits.tilt_max_deg = 55.0;
  return af;
}

std::vector<double> random_vector(std::mt19937& rng, int n, double scale) {
  std::uniform_real_distribution<double> U(-scale, scale);
  std::vector<double> v(static_cast<std::size_t>(n));
  for (double& e : v) e = U(rng);
  return v;
}

TEST(OcpConstraints, AirframeKeysBecomeTheirClosedForms) {
  const airframe::Airframe af = constrained_airframe();
  const QuadrotorMpcc m = build_quadrotor_mpcc(af);
  const OcpProblem& pb = m.problem;
  ASSERT_EQ(pb.constraints.size(), 2u);
  EXPECT_EQ(pb.constraints[0].name, "collective_thrust");
  EXPECT_FALSE(pb.constraints[0].soft);
  EXPECT_EQ(pb.constraints[0].lower, 2.0);
  EXPECT_EQ(pb.constraints[0].upper, 30.0);
  EXPECT_EQ(pb.constraints[1].name, "tilt");
  EXPECT_TRUE(pb.constraints[1].soft);
  EXPECT_TRUE(std::isinf(pb.constraints[1].lower));
  for (const auto& c : pb.constraints) {
    EXPECT_EQ(c.first_stage, 1);
    EXPECT_EQ(c.last_stage, pb.horizon);
  }
  // A unit quaternion tilted by exactly 55 deg about a horizontal axis sits on the tilt bound.
  const models::StateLayout L(af.params.n_rotors());
  std::vector<double> x(static_cast<std::size_t>(pb.nx()), 0.0), u(pb.nu(), 0.0), p(pb.np(), 0.0);
  const double half = 0.5 * 55.0 * kPi / 180.0, ax = std::cos(0.3), ay = std::sin(0.3);
  x[L.q] = std::cos(half);
  x[L.q + 1] = std::sin(half) * ax;
  x[L.q + 2] = std::sin(half) * ay;
  for (int i = 0; i < 4; ++i) x[L.f + i] = 1.0 + i;  // 10 N in total
  const auto out = sym::Interpreter(constraint_function(pb))({x, u, p});
  EXPECT_NEAR(out[kConstrH][0], 10.0 / af.params.mass, 1e-14);
  EXPECT_NEAR(out[kConstrH][1], pb.constraints[1].upper, 1e-15);
  // R(q)_33 = cos(tilt) on the bound.
  EXPECT_NEAR(1.0 - 2.0 * out[kConstrH][1], std::cos(55.0 * kPi / 180.0), 1e-15);
  // Without the keys, no constraint.
  EXPECT_TRUE(
      build_quadrotor_mpcc(airframe::Airframe::paper_default()).problem.constraints.empty());
}

TEST(OcpConstraints, JacobiansAndHessianMatchFiniteDifferences) {
  const QuadrotorMpcc m = build_quadrotor_mpcc(constrained_airframe());
  const OcpProblem& pb = m.problem;
  const int nx = pb.nx(), nu = pb.nu(), nc = static_cast<int>(pb.constraints.size());
  const sym::Interpreter f(constraint_function(pb)), hess(constraint_hessian_function(pb));
  std::mt19937 rng(3);
  for (int trial = 0; trial < 5; ++trial) {
    const auto x = random_vector(rng, nx, 1.0), u = random_vector(rng, nu, 1.0);
    const auto p = random_vector(rng, pb.np(), 1.0), mu = random_vector(rng, nc, 2.0);
    const auto base = f({x, u, p});
    const double h = 1e-6;
    double err_j = 0.0, err_h = 0.0;
    for (int j = 0; j < nx + nu; ++j) {
      auto xp = x, xm = x, up = u, um = u;
      if (j < nx) {
        xp[j] += h;
        xm[j] -= h;
      } else {
        up[j - nx] += h;
        um[j - nx] -= h;
      }
      const auto fp = f({xp, up, p}), fm = f({xm, um, p});
      for (int i = 0; i < nc; ++i) {
        const double fd = (fp[kConstrH][i] - fm[kConstrH][i]) / (2 * h);
        const double an = j < nx ? base[kConstrC][i * nx + j] : base[kConstrD][i * nu + j - nx];
        err_j = std::max(err_j, std::abs(fd - an));
      }
      // Column j of the Hessian of mu'h from differences of mu'[C D].
      const auto hs = hess({x, u, p, mu});
      for (int r = 0; r < nx + nu; ++r) {
        double dp = 0.0, dm = 0.0;
        for (int i = 0; i < nc; ++i) {
          dp += mu[i] * (r < nx ? fp[kConstrC][i * nx + r] : fp[kConstrD][i * nu + r - nx]);
          dm += mu[i] * (r < nx ? fm[kConstrC][i * nx + r] : fm[kConstrD][i * nu + r - nx]);
        }
        const double fd = (dp - dm) / (2 * h);
        double an;
        if (r < nx && j < nx)
          an = hs[0][r * nx + j];
        else if (r >= nx && j < nx)
          an = hs[1][(r - nx) * nx + j];
        else if (r < nx)
          an = hs[1][(j - nx) * nx + r];
        else
          an = hs[2][(r - nx) * nu + j - nx];
        err_h = std::max(err_h, std::abs(fd - an));
      }
    }
    EXPECT_LE(err_j, 1e-8);
    EXPECT_LE(err_h, 1e-8);
  }
  // The pattern: collective thrust on the rotor thrusts only, tilt on q_x, q_y only.
  const auto pat = constraint_z_pattern(pb);
  const models::StateLayout L(4);
  for (int j = 0; j < nu + nx; ++j) {
    const int xi = j - nu;
    EXPECT_EQ(pat[0][j], xi >= L.f && xi < L.f + 4) << j;
    EXPECT_EQ(pat[1][j], xi == L.q + 1 || xi == L.q + 2) << j;
  }
}

void expect_invalid(OcpProblem pb, const std::string& needle) {
  try {
    validate(pb);
    ADD_FAILURE() << "accepted, expected: " << needle;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(OcpConstraints, BadDescriptionsAreRejected) {
  const OcpProblem good = build_quadrotor_mpcc(constrained_airframe()).problem;
  validate(good);
  auto with = [&](auto edit) {
    OcpProblem pb = good;
    edit(pb.constraints[1]);
    return pb;
  };
  expect_invalid(with([](StageConstraint& c) { c.h = c.h + sym::Expr::symbol("stray"); }),
                 "'tilt': h uses symbol stray");
  expect_invalid(with([](StageConstraint& c) { c.lower = 1.0, c.upper = 0.5; }), "empty or NaN");
  expect_invalid(with([](StageConstraint& c) { c.upper = std::nan(""); }), "empty or NaN");
  expect_invalid(with([](StageConstraint& c) { c.upper = INFINITY; }), "both bounds are infinite");
  expect_invalid(with([](StageConstraint& c) { c.last_stage = 21; }), "stages 1..21 outside 0..20");
  expect_invalid(with([](StageConstraint& c) { c.first_stage = 0; }), "would be a constant");
  expect_invalid(with([&](StageConstraint& c) { c.h = c.h + good.u[0]; }),
                 "depends on u, so it cannot reach stage N");
  expect_invalid(with([](StageConstraint& c) { c.l1_weight = c.l2_weight = 0.0; }),
                 "soft slack weights");
  expect_invalid(with([](StageConstraint& c) { c.soft = false; }),
                 "a hard constraint has no slack");
  expect_invalid(with([](StageConstraint& c) { c.name = "collective_thrust"; }), "used twice");
  // A row on u that stops at N-1 is fine, also on stage 0.
  OcpProblem ok = good;
  ok.constraints[1].h = ok.u[0] * ok.u[0];
  ok.constraints[1].first_stage = 0;
  ok.constraints[1].last_stage = ok.horizon - 1;
  validate(ok);
}

}  // namespace
}  // namespace loong::ocp
