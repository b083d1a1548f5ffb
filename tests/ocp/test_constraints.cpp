// General stage constraints of the OCP description (ocp_problem.hpp, constraint_functions.hpp):
// the airframe's optional keys become the rows their closed forms say; the emitted h, C = dh/dx,
// D = dh/du and the Hessian of mu'h match central finite differences of the interpreted h and
// Jacobians; the z-column pattern is the structural one; bad descriptions are rejected naming
// the constraint and the reason.
#include <gtest/gtest.h>

#include <algorithm>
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
  ASSERT_EQ(pb.constraints.size(), 9u);  // collective thrust, 8 tilt rows
  EXPECT_EQ(pb.constraints[0].name, "collective_thrust");
  EXPECT_FALSE(pb.constraints[0].soft);
  EXPECT_EQ(pb.constraints[0].lower, 2.0);
  EXPECT_EQ(pb.constraints[0].upper, 30.0);
  for (int j = 1; j < 9; ++j) {
    EXPECT_EQ(pb.constraints[j].name, "tilt_" + std::to_string(j - 1));
    EXPECT_TRUE(pb.constraints[j].soft);
    EXPECT_TRUE(std::isinf(pb.constraints[j].lower));
  }
  for (const auto& c : pb.constraints) {
    EXPECT_EQ(c.first_stage, 1);
    EXPECT_EQ(c.last_stage, pb.horizon);
  }
  const models::StateLayout L(af.params.n_rotors());
  const sym::Interpreter f(constraint_function(pb));
  std::vector<double> x(static_cast<std::size_t>(pb.nx()), 0.0), u(pb.nu(), 0.0), p(pb.np(), 0.0);
  for (int i = 0; i < 4; ++i) x[L.f + i] = 1.0 + i;  // 10 N in total
  // A unit quaternion tilted by exactly 55 deg about the horizontal axis at angle psi.
  auto tilted = [&](double tilt_deg, double psi) {
    const double half = 0.5 * tilt_deg * kPi / 180.0;
    x[L.q] = std::cos(half);
    x[L.q + 1] = std::sin(half) * std::cos(psi);
    x[L.q + 2] = std::sin(half) * std::sin(psi);
    return f({x, u, p})[kConstrH];
  };
  const double bound = pb.constraints[1].upper;
  // Between rows j and j + 1 (psi = (j + 1/2) pi / 4) the octagon's vertex lies on the tilt
  // disc: exactly 55 deg meets both rows, every other row holds strictly.
  for (int j = 0; j < 8; ++j) {
    const auto h = tilted(55.0, (j + 0.5) * kPi / 4.0);
    EXPECT_NEAR(h[0], 10.0 / af.params.mass, 1e-14);
    for (int r = 0; r < 8; ++r) {
      if (r == j || r == (j + 1) % 8)
        EXPECT_NEAR(h[1 + r], bound, 1e-15) << j << " " << r;
      else
        EXPECT_LT(h[1 + r], bound - 1e-3) << j << " " << r;
    }
  }
  // Any direction: 55 deg is at or beyond the bound (the octagon lies inside the disc), 55.5
  // deg beyond it, and 50.4 deg (the
  // octagon's inner radius for 55 deg is 2 asin(cos(pi/8) sin(27.5 deg)) = 50.5 deg) inside.
  for (int a = 0; a < 36; ++a) {
    const double psi = a * kPi / 18.0;
    auto hmax = [](const std::vector<double>& h) {
      return *std::max_element(h.begin() + 1, h.end());
    };
    EXPECT_GE(hmax(tilted(55.0, psi)), bound - 1e-15);  // inside the disc: never allowed beyond
    EXPECT_GT(hmax(tilted(55.5, psi)) - bound, 0.0) << psi;
    EXPECT_LT(hmax(tilted(50.4, psi)), bound);
  }
  // Without the keys, no constraint.
  EXPECT_TRUE(
      build_quadrotor_mpcc(airframe::Airframe::paper_default()).problem.constraints.empty());
}

TEST(OcpConstraints, JacobiansAndHessianMatchFiniteDifferences) {
  QuadrotorMpcc m = build_quadrotor_mpcc(constrained_airframe());
  OcpProblem& pb = m.problem;
  // A nonlinear row in x and u next to the linear ones, so the Hessian of mu'h is not zero.
  {
    StageConstraint c;
    c.name = "speed_times_rate";
    c.h = pb.x[7] * pb.x[7] + pb.x[8] * pb.u[0] + sym::sin(pb.x[4]) * pb.u[1];
    c.upper = 100.0;
    c.last_stage = pb.horizon - 1;
    pb.constraints.push_back(c);
    validate(pb);
  }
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
  // The pattern: collective thrust on the rotor thrusts only, the tilt rows on q_x and q_y (the
  // rows at 90 and 270 deg on q_y only, at 0 and 180 on q_x only).
  const auto pat = constraint_z_pattern(pb);
  const models::StateLayout L(4);
  for (int j = 0; j < nu + nx; ++j) {
    const int xi = j - nu;
    EXPECT_EQ(pat[0][j], xi >= L.f && xi < L.f + 4) << j;
    EXPECT_EQ(pat[1][j], xi == L.q + 1) << j;
    EXPECT_EQ(pat[2][j], xi == L.q + 1 || xi == L.q + 2) << j;
    EXPECT_EQ(pat[3][j], xi == L.q + 2) << j;
    EXPECT_EQ(pat[9][j], j == 0 || j == 1 || xi == 4 || xi == 7 || xi == 8) << j;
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
                 "'tilt_0': h uses symbol stray");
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
