// General constraints end to end: an airframe file with the optional keys
// (limits.collective_thrust, limits.tilt_max_deg) generates, compiles and flies. Oracles: the
// airframe's own bounds (the flown collective thrust never exceeds the key's maximum, and it
// reaches it: without the key the same loop flies well above it), the tilt of every planned
// state against the key, and the scaled KKT residuals of solve() with a row active (which then
// includes the rows' multipliers and, in exact-Hessian mode, their curvature).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "airframe/airframe.hpp"
#include "solver/airframe_bounds.hpp"
#include "solver/circle_scenario.hpp"
#include "solver/mpcc_solver.hpp"

namespace {

using loong::solver::MpccSolver;
using loong::solver::SolverStatus;
constexpr double kPi = 3.14159265358979323846;

std::filesystem::path scratch() {
  return std::filesystem::path(LOONG_BINARY_DIR) / "test-solvers";
}

// airframes/default.yaml under another name with extra lines under `limits:`.
std::filesystem::path airframe_with(const std::string& name, const std::string& limits) {
  std::ifstream in(LOONG_SOURCE_DIR "/airframes/default.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  s.replace(s.find("name: loong_default"), std::string("name: loong_default").size(),
            "name: " + name);
  s.replace(s.find("limits:\n"), 8, "limits:\n" + limits);
  std::filesystem::create_directories(scratch());
  const auto path = scratch() / (name + ".yaml");
  std::ofstream(path) << s;
  return path;
}

double tilt_deg(const MpccSolver& s, int k) {
  const double* q = s.x(k).data() + s.iface().idx_q;
  const double n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  const double r33 = (q[0] * q[0] - q[1] * q[1] - q[2] * q[2] + q[3] * q[3]) / n2;
  return std::acos(std::clamp(r33, -1.0, 1.0)) * 180.0 / kPi;
}

double circle_thrust_tail(const std::filesystem::path& file, double* max_thrust, int* failures,
                          std::optional<MpccSolver>* keep = nullptr) {
  const auto af = loong::airframe::load_airframe(file.string());
  MpccSolver s = MpccSolver::from_airframe(file, scratch());
  const auto box = loong::solver::mpcc_boxes(af);
  loong::solver::CircleScenario sc;
  sc.radius = 10.0;
  sc.tube_half_width = 1.0;
  sc.steps = 300;
  const auto log = loong::solver::run_circle(s, sc, box.x_lo, box.x_hi, box.u_lo, box.u_hi);
  *max_thrust = *std::max_element(log.collective_thrust.begin(), log.collective_thrust.end());
  *failures = log.failures;
  double tail = 0.0;
  for (int i = sc.steps - 60; i < sc.steps; ++i) tail = std::max(tail, log.collective_thrust[i]);
  if (keep) keep->emplace(std::move(s));
  return tail;
}

TEST(GeneralConstraints, ClosedLoopCircleKeepsTheCollectiveThrustBound) {
  const double mass = 1.55, a_max = 25.0;
  double free_max = 0.0, max_thrust = 0.0;
  int failures = 0;
  circle_thrust_tail(LOONG_SOURCE_DIR "/airframes/default.yaml", &free_max, &failures);
  EXPECT_GT(free_max, 1.2 * a_max * mass);  // without the key the loop flies far above it
  const double tail =
      circle_thrust_tail(airframe_with("constr_thrust25", "  collective_thrust: [2.0, 25.0]\n"),
                         &max_thrust, &failures);
  std::printf("collective thrust: max %.4f N, tail %.4f N, bound %.4f N (free flight %.3f N)\n",
              max_thrust, tail, a_max * mass, free_max);
  EXPECT_EQ(failures, 0);
  EXPECT_LE(max_thrust, a_max * mass + 1e-6);  // hard: never above the bound
  EXPECT_GE(tail, 0.98 * a_max * mass);        // and active
}

TEST(GeneralConstraints, ClosedLoopCircleKeepsTheTiltBound) {
  const double tilt_max = 50.0;
  double max_thrust = 0.0;
  int failures = 0;
  std::optional<MpccSolver> solver;
  circle_thrust_tail(airframe_with("constr_tilt50", "  tilt_max_deg: 50\n"), &max_thrust, &failures,
                     &solver);
  const MpccSolver& s = *solver;
  // The last plan: tilt within the bound from stage 2 on (stage 1's attitude is fixed by x_0's
  // rates), and the bound reached (at full thrust the circle wants ~70 deg of bank).
  double worst = 0.0;
  for (int k = 2; k <= s.horizon(); ++k) worst = std::max(worst, tilt_deg(s, k));
  std::printf("planned tilt max %.4f deg (bound %.1f)\n", worst, tilt_max);
  EXPECT_EQ(failures, 0);
  EXPECT_LE(worst, tilt_max + 1e-3);
  EXPECT_GE(worst, 45.96 - 1.0);  // the octagon's inner radius for 50 deg: 45.96 deg
}

TEST(GeneralConstraints, SolveReachesKktPointWithTheTiltRowActive) {
  // A fixed curved path (6 m circle, 8 m/s progress guess): it asks for ~25 deg of bank; the
  // bound of 15 deg is active on many stages.
  for (int exact = 0; exact <= 1; ++exact) {
    SCOPED_TRACE(exact);
    MpccSolver s = MpccSolver::from_airframe(airframe_with("constr_tilt15", "  tilt_max_deg: 15\n"),
                                             scratch());
    const auto& I = s.iface();
    std::vector<double> x0(s.x(0).begin(), s.x(0).end());
    x0[I.idx_p] = 6.0;
    x0[I.idx_p + 2] = 1.5;
    ASSERT_EQ(s.reset(x0), SolverStatus::kSolved);
    ASSERT_EQ(s.set_x0(x0), SolverStatus::kSolved);
    std::vector<double> p(s.np(), 0.0);
    for (int k = 0; k <= s.horizon(); ++k) {
      const double th = 8.0 * k * s.dt();
      double pd[3], t[3];
      loong::solver::circle_point(6.0, 1.5, th, pd, t);
      p[I.par_theta_hat] = th;
      for (int i = 0; i < 3; ++i) {
        p[I.par_path_point + i] = pd[i];
        p[I.par_tangent + i] = t[i];
      }
      ASSERT_EQ(s.set_params(k, p), SolverStatus::kSolved);
    }
    s.options().kkt_tol = 1e-8;
    s.options().qp_tol = 1e-10;
    s.options().qp_max_iter = 100;
    s.options().exact_hessian = exact;
    ASSERT_EQ(s.rti_step(), SolverStatus::kSolved);
    const SolverStatus st = s.solve(60);
    const auto& stats = s.stats();
    double worst = 0.0;
    for (int k = 2; k <= s.horizon(); ++k) worst = std::max(worst, tilt_deg(s, k));
    std::printf("%s: %s after %d SQP iterations, KKT %.1e %.1e %.1e %.1e, tilt max %.4f deg\n",
                exact ? "exact Hessian" : "Gauss-Newton", loong::solver::to_string(st),
                stats.sqp_iter, stats.kkt_stat, stats.kkt_eq, stats.kkt_ineq, stats.kkt_comp,
                worst);
    EXPECT_TRUE(st == SolverStatus::kSolved || st == SolverStatus::kSoftened);
    EXPECT_LE(std::max({stats.kkt_stat, stats.kkt_eq, stats.kkt_ineq, stats.kkt_comp}), 1e-8);
    EXPECT_LE(worst, 15.0 + 1e-4);
    EXPECT_GE(worst, 13.85);  // active (the octagon's inner radius for 15 deg: 13.852)
  }
}

}  // namespace
