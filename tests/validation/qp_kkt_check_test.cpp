// The UMFPACK QP oracle (validation/qp_kkt_check.hpp) on hand-made QPs whose solution is known in
// closed form, including a degenerate active set (linearly dependent active constraints), where
// the fixed-active-set KKT matrix is singular while the primal solution is unique.
#include <gtest/gtest.h>

#include <array>

#include "validation/qp_kkt_check.hpp"

namespace loong::validation {
namespace {

// One state, one input, two stages: x_{k+1} = x_k + u_k, x_0 = 0,
//   min 1/2 (u_0^2 + u_1^2) - 10 x_1 - 10 x_2   s.t.  x_k <= 1 (k = 1, 2),  u_1 <= ubu_1.
// With ubu_1 = 0 the optimum is u = (1, 0), x = (0, 1, 1) and all three bounds are active, but
// x_2 = x_1 + u_1 makes any one of them a consequence of the other two: the multipliers are not
// unique (pi_0 = -1, pi_1 = -lam_u, lam_x1 = 9 + lam_u, lam_x2 = 10 - lam_u for 0 <= lam_u <= 10),
// the primal point is.
struct TinyQp {
  static constexpr int n = 2;
  std::array<int, 1> idxbx{0};
  std::array<double, 1> x0{0.0};
  std::array<double, n> A{1.0, 1.0}, B{1.0, 1.0}, c{0.0, 0.0};
  std::array<double, n + 1> Q{0.0, 0.0, 0.0}, q{0.0, -10.0, -10.0};
  std::array<double, n> S{0.0, 0.0}, R{1.0, 1.0}, r{0.0, 0.0};
  std::array<double, n> lbu{0.0, 0.0}, ubu{0.0, 0.0};
  std::array<unsigned char, n> mask_lbu{0, 0}, mask_ubu{0, 1};
  std::array<double, n + 1> lbx{0.0, 0.0, 0.0}, ubx{0.0, 1.0, 1.0};
  std::array<unsigned char, n + 1> mask_lbx{0, 0, 0}, mask_ubx{0, 1, 1};
  std::array<double, 1> D{0.0}, d{0.0}, zl{0.0}, Zl{0.0}, s{0.0}, lam_g{0.0}, lam_s{0.0};
  std::array<unsigned char, 1> mask_g{0};
  // Solution and multipliers (sign convention of templates/qp/ocp_qp.h).
  std::array<double, n + 1> x{0.0, 1.0, 1.0};
  std::array<double, n> u{1.0, 0.0}, pi{-1.0, -2.0};
  std::array<double, n> lam_lbu{0.0, 0.0}, lam_ubu{0.0, 2.0};
  std::array<double, n + 1> lam_lbx{0.0, 0.0, 0.0}, lam_ubx{0.0, 11.0, 8.0};

  lrti_qp_view view() const {
    lrti_qp_view v{};
    v.nx = 1;
    v.nu = 1;
    v.n = n;
    v.nbx = v.nbx_a = 1;
    v.ng = 0;
    v.ng_a = v.ngc = v.ngc_a = 1;
    v.g_first = v.g_last = 1;
    v.idxbx = idxbx.data();
    v.x0 = x0.data();
    v.A = A.data();
    v.B = B.data();
    v.c = c.data();
    v.Q = Q.data();
    v.S = S.data();
    v.R = R.data();
    v.q = q.data();
    v.r = r.data();
    v.lbu = lbu.data();
    v.ubu = ubu.data();
    v.mask_lbu = mask_lbu.data();
    v.mask_ubu = mask_ubu.data();
    v.lbx = lbx.data();
    v.ubx = ubx.data();
    v.mask_lbx = mask_lbx.data();
    v.mask_ubx = mask_ubx.data();
    v.D = D.data();
    v.d = d.data();
    v.zl = zl.data();
    v.Zl = Zl.data();
    v.mask_g = mask_g.data();
    v.x = x.data();
    v.u = u.data();
    v.pi = pi.data();
    v.lam_lbu = lam_lbu.data();
    v.lam_ubu = lam_ubu.data();
    v.lam_lbx = lam_lbx.data();
    v.lam_ubx = lam_ubx.data();
    v.lam_g = lam_g.data();
    v.s = s.data();
    v.lam_s = lam_s.data();
    return v;
  }
};

// Stationarity: u_0 + pi_0 = 0, u_1 + pi_1 + lam_u = 0, -10 + pi_1 - pi_0 + lam_x1 = 0,
// -10 - pi_1 + lam_x2 = 0: with lam_u = 2, pi = (-1, -2), lam_x = (11, 8) every residual is 0.
TEST(QpKktCheck, DegenerateActiveSetLeavesOutTheDependentConstraint) {
  const TinyQp qp;
  const QpKktCheck c = check_qp(qp.view());
  ASSERT_TRUE(c.ok) << c.failure;
  EXPECT_EQ(c.n_active, 3);
  EXPECT_EQ(c.n_dependent, 1);
  EXPECT_LE(c.max_residual(), 1e-14);
  EXPECT_LE(c.max_solution_diff, 1e-14);
}

// A wrong primal point on the same active set: the oracle's solution is still the true one.
TEST(QpKktCheck, DegenerateActiveSetStillMeasuresTheSolutionError) {
  TinyQp qp;
  qp.u[0] = 0.9;  // x_1 would be 0.9: 0.1 from the oracle's u_0 = 1
  qp.x[1] = 0.9;
  qp.x[2] = 0.9;
  const QpKktCheck c = check_qp(qp.view());
  ASSERT_TRUE(c.ok) << c.failure;
  EXPECT_EQ(c.n_dependent, 1);
  EXPECT_NEAR(c.max_solution_diff, 0.1, 1e-12);
}

// Without the bound on u_1 the active set is regular: nothing is left out. Both state bounds
// stay active (u = (1, 0)) and the multipliers are unique: pi = (-1, 0), lam_x = (9, 10).
TEST(QpKktCheck, RegularActiveSetHasNoDependentConstraint) {
  TinyQp qp;
  qp.mask_ubu[1] = 0;
  qp.lam_ubu[1] = 0.0;
  qp.pi = {-1.0, 0.0};
  qp.lam_ubx = {0.0, 9.0, 10.0};
  const QpKktCheck c = check_qp(qp.view());
  ASSERT_TRUE(c.ok) << c.failure;
  EXPECT_EQ(c.n_active, 2);
  EXPECT_EQ(c.n_dependent, 0);
  EXPECT_LE(c.max_residual(), 1e-14);
  EXPECT_LE(c.max_solution_diff, 1e-14);
}

// A general row (lrti_qp_view's Cg, Dg, lg, ug, ABI 3) on the same two-stage chain without
// boxes: min 1/2 (u_0^2 + u_1^2) - 10 x_2 s.t. x_1 + u_1 <= 1 on stage 1 (i.e. x_2 <= 1).
// Hard: u = (0.5, 0.5), x = (0, 0.5, 1), pi = (-0.5, -10), lam_ug = 9.5. Soft with L1 weight 2
// and L2 weight 1 (below the multiplier 9.5, so the slack opens): x_2 = 1 + su, lam_ug = 2 + su,
// u_1 + pi_1 + lam_ug = 0 with u_0 = u_1 = x_2 / 2 and pi_1 = -10 give x_2 = 6, su = 5,
// lam_ug = 7, pi_0 = -3, lam_su = 0.
struct GenRowQp {
  static constexpr int n = 2;
  std::array<int, 1> idxbx{0};
  std::array<double, 1> x0{0.0};
  std::array<double, n> A{1.0, 1.0}, B{1.0, 1.0}, c{0.0, 0.0};
  std::array<double, n + 1> Q{0.0, 0.0, 0.0}, q{0.0, 0.0, -10.0};
  std::array<double, n> S{0.0, 0.0}, R{1.0, 1.0}, r{0.0, 0.0};
  std::array<double, n> lbu{0.0, 0.0}, ubu{0.0, 0.0};
  std::array<unsigned char, n> mask_lbu{0, 0}, mask_ubu{0, 0};
  std::array<double, n + 1> lbx{0.0, 0.0, 0.0}, ubx{0.0, 0.0, 0.0};
  std::array<unsigned char, n + 1> mask_lbx{0, 0, 0}, mask_ubx{0, 0, 0};
  std::array<double, 1> D{0.0}, d{0.0}, zl{0.0}, Zl{0.0}, s{0.0}, lam_g{0.0}, lam_s{0.0};
  std::array<unsigned char, 1> mask_g{0};
  // The general row, stages 0..2 (only stage 1 enabled).
  std::array<double, n + 1> Cg{0.0, 1.0, 0.0}, Dg{0.0, 1.0, 0.0}, lg{0.0, 0.0, 0.0},
      ug{0.0, 1.0, 0.0};
  std::array<unsigned char, n + 1> mask_lg{0, 0, 0}, mask_ug{0, 1, 0}, soft{0, 0, 0};
  std::array<double, n + 1> zl_gen{0.0, 0.0, 0.0}, Zl_gen{0.0, 0.0, 0.0};
  std::array<double, n + 1> lam_lg{0.0, 0.0, 0.0}, lam_ug{0.0, 9.5, 0.0}, sl{0.0, 0.0, 0.0},
      su{0.0, 0.0, 0.0}, lam_sl{0.0, 0.0, 0.0}, lam_su{0.0, 0.0, 0.0};
  std::array<double, n + 1> x{0.0, 0.5, 1.0};
  std::array<double, n> u{0.5, 0.5}, pi{-0.5, -10.0};
  std::array<double, n> lam_lbu{0.0, 0.0}, lam_ubu{0.0, 0.0};
  std::array<double, n + 1> lam_lbx{0.0, 0.0, 0.0}, lam_ubx{0.0, 0.0, 0.0};

  void make_soft() {
    soft[1] = 1;
    zl_gen[1] = 2.0;
    Zl_gen[1] = 1.0;
    x = {0.0, 3.0, 6.0};
    u = {3.0, 3.0};
    pi = {-3.0, -10.0};
    lam_ug[1] = 7.0;
    su[1] = 5.0;
    lam_su[1] = 0.0;
  }

  lrti_qp_view view() const {
    lrti_qp_view v{};
    v.nx = 1;
    v.nu = 1;
    v.n = n;
    v.nbx = v.nbx_a = 1;
    v.ng = 0;
    v.ng_a = v.ngc = v.ngc_a = 1;
    v.g_first = v.g_last = 1;
    v.idxbx = idxbx.data();
    v.x0 = x0.data();
    v.A = A.data();
    v.B = B.data();
    v.c = c.data();
    v.Q = Q.data();
    v.S = S.data();
    v.R = R.data();
    v.q = q.data();
    v.r = r.data();
    v.lbu = lbu.data();
    v.ubu = ubu.data();
    v.mask_lbu = mask_lbu.data();
    v.mask_ubu = mask_ubu.data();
    v.lbx = lbx.data();
    v.ubx = ubx.data();
    v.mask_lbx = mask_lbx.data();
    v.mask_ubx = mask_ubx.data();
    v.D = D.data();
    v.d = d.data();
    v.zl = zl.data();
    v.Zl = Zl.data();
    v.mask_g = mask_g.data();
    v.x = x.data();
    v.u = u.data();
    v.pi = pi.data();
    v.lam_lbu = lam_lbu.data();
    v.lam_ubu = lam_ubu.data();
    v.lam_lbx = lam_lbx.data();
    v.lam_ubx = lam_ubx.data();
    v.lam_g = lam_g.data();
    v.s = s.data();
    v.lam_s = lam_s.data();
    v.ngen = v.ngen_a = 1;
    v.Cg = Cg.data();
    v.Dg = Dg.data();
    v.lg = lg.data();
    v.ug = ug.data();
    v.mask_lg = mask_lg.data();
    v.mask_ug = mask_ug.data();
    v.soft_gen = soft.data();
    v.zl_gen = zl_gen.data();
    v.Zl_gen = Zl_gen.data();
    v.lam_lg = lam_lg.data();
    v.lam_ug = lam_ug.data();
    v.sl = sl.data();
    v.su = su.data();
    v.lam_sl = lam_sl.data();
    v.lam_su = lam_su.data();
    return v;
  }
};

TEST(QpKktCheck, HardGeneralRowAtItsBound) {
  const GenRowQp qp;
  const QpKktCheck c = check_qp(qp.view());
  ASSERT_TRUE(c.ok) << c.failure;
  EXPECT_EQ(c.n_active, 1);
  EXPECT_LE(c.max_residual(), 1e-14);
  EXPECT_LE(c.max_solution_diff, 1e-14);
}

TEST(QpKktCheck, SoftGeneralRowWithAnOpenSlack) {
  GenRowQp qp;
  qp.make_soft();
  const QpKktCheck c = check_qp(qp.view());
  ASSERT_TRUE(c.ok) << c.failure;
  EXPECT_EQ(c.n_active, 1);  // the row; its slack (su = 5 > lam_su = 0) is not at its bound
  EXPECT_LE(c.max_residual(), 1e-14);
  EXPECT_LE(c.max_solution_diff, 1e-14);
}

// The oracle sees a wrong multiplier of the row (stationarity) and a point that moved off the
// row's optimum (the UMFPACK solution is the true one).
TEST(QpKktCheck, GeneralRowErrorsAreMeasured) {
  GenRowQp hard;
  hard.lam_ug[1] = 9.0;  // u_1 + pi_1 + lam = -0.5, x_1: -pi_0 + pi_1 + lam = -0.5
  EXPECT_NEAR(check_qp(hard.view()).stat, 0.5, 1e-14);
  GenRowQp soft;
  soft.make_soft();
  soft.su[1] = 4.0;  // slack stationarity: zl + Zl su - lam_ug - lam_su = 2 + 4 - 7 = -1
  const QpKktCheck c = check_qp(soft.view());
  ASSERT_TRUE(c.ok) << c.failure;
  EXPECT_NEAR(c.stat, 1.0, 1e-14);
  EXPECT_NEAR(c.primal, 1.0, 1e-14);                   // x_2 = 6 > ug + su = 5
  EXPECT_NEAR(c.max_solution_diff * 6.0, 1.0, 1e-12);  // su 4 vs 5, relative to max |x| = 6
}

}  // namespace
}  // namespace loong::validation
