// The failing mechanism of the SUPER-map flight, tested at its recorded state: at 1.13 s the
// front-end reference's usable path ended 11.6 m ahead (the observed-space end) while the
// vehicle flew at 19.5 m/s, tilted 71 deg forward (z_B = (-0.14, 0.93, 0.33)) at 17.9 m/s^2
// collective. With the zero-tangent braking (isotropic 3-D tracking of the braking points) the
// first RTI step cut all rotor thrusts to zero for the whole horizon and its plan fell from
// 1.85 m to 0.28 m; the vehicle followed it into the ground at 1.71 s. The along-track soft
// braking (mpcc_controller.cpp) must keep the plan's height. Measured over 12 cycles from this
// state: zero-tangent braking (main at e422428) plans down to 1.32 m with the collective at 0;
// along-track soft braking 1.67 m, collective >= 10.4 m/s^2.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "airframe/airframe.hpp"
#include "scenario/mpcc_controller.hpp"

namespace loong::scenario {
namespace {

// A straight level path along +y from `origin`, whose usable part ends `end` metres in (infinite:
// open), like the front-end reference before and after the observed-space end came into view.
class StraightPath final : public ReferenceSource {
 public:
  explicit StraightPath(const Eigen::Vector3d& origin) : origin_(origin) {}
  std::string name() const override { return "straight-test"; }
  void reset(const Mission&, const Eigen::VectorXd&) override {}
  bool update(const ControllerInput&, double, const Eigen::Vector3d&) override { return true; }
  void sample(double theta, Eigen::Vector3d& point, Eigen::Vector3d& tangent) const override {
    point = origin_ + theta * Eigen::Vector3d::UnitY();
    tangent = Eigen::Vector3d::UnitY();
  }
  const corridor::Polytope& corridor() const override { return none_; }
  double project(const Eigen::Vector3d& p) const override { return p.y() - origin_.y(); }
  double remaining(double theta) const override { return end - theta; }
  double end = std::numeric_limits<double>::infinity();

 private:
  Eigen::Vector3d origin_;
  corridor::Polytope none_;
};

TEST(MpccBraking, PlanKeepsItsHeightBrakingFromFullForwardTiltForAnObservedEnd) {
  const std::string path = LOONG_SOURCE_DIR "/airframes/default.yaml";
  const airframe::Airframe af = airframe::load_airframe(path);
  solver::MpccSolver solver = solver::MpccSolver::from_airframe(path);
  const loong_solver_interface& I = solver.iface();

  // The state recorded at 1.13 s (SUPER map, main at e422428), moved to the path's origin.
  const Eigen::Vector3d origin(0.0, 0.0, 1.85);
  const double tilt = std::acos(0.33);  // about -x: z_B = (0, sin, cos), forward along +y
  const Eigen::Quaterniond q(Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitX()));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(I.nx);
  x.segment<3>(I.idx_p) = origin;
  x.segment<4>(I.idx_q) << q.w(), q.x(), q.y(), q.z();
  x.segment<3>(I.idx_v) << 0.0, 19.5, 0.15;
  x.segment(I.idx_f, I.n_rotors).setConstant(17.86 * I.mass / I.n_rotors);

  StraightPath ref(origin);
  MpccControllerConfig mc = mpcc_controller_config(af);
  mc.braking.eta = 0.5;  // the front end's setting (cli/cmd_sim.cpp)
  MpccController ctl(solver, ref, mc);

  Mission m;
  m.start = origin;
  m.goal = origin + Eigen::Vector3d(0.0, 90.0, 0.0);  // far: the braking end is not the goal
  m.yaw = 0.5 * 3.14159265358979323846;
  ctl.reset(m, x);  // the open path: the warm start is the contouring plan, full speed ahead

  ref.end = 11.6;  // the observed-space end comes into view
  SensedCloud none;
  ControllerInput in;
  in.state = &x;
  in.sensed = &none;
  ControllerOutput out;
  // 0.12 s of braking cycles; the estimate follows the plan exactly (one control period on,
  // linear between stages), so any fall is the plan's own.
  double z_min = std::numeric_limits<double>::infinity(), thrust_min = z_min;
  for (int cycle = 1; cycle <= 12; ++cycle) {
    in.time = 0.01 * cycle;
    ctl.step(in, out);
    ASSERT_EQ(out.status, ControllerStatus::kOk) << out.message;
    ASSERT_TRUE(ctl.braking());
    for (int k = 0; k <= I.n; ++k) {
      const auto xk = solver.x(k);
      z_min = std::min(z_min, xk[I.idx_p + 2]);
      double f = 0.0;
      for (int i = 0; i < I.n_rotors; ++i) f += xk[I.idx_f + i];
      thrust_min = std::min(thrust_min, f / I.mass);
    }
    const auto x0 = solver.x(0), x1 = solver.x(1);
    for (int i = 0; i < I.idx_f; ++i) x[i] = (2.0 * x0[i] + x1[i]) / 3.0;
    x.segment<4>(I.idx_q).normalize();
  }
  std::printf(
      "plans: lowest z %.3f m (start %.2f), least collective %.2f m/s^2; vehicle at "
      "0.12 s: y %.2f m, z %.3f m, speed %.2f m/s\n",
      z_min, origin.z(), thrust_min, x[I.idx_p + 1], x[I.idx_p + 2], x.segment<3>(I.idx_v).norm());
  EXPECT_GE(z_min, origin.z() - 0.3);
  EXPECT_GT(thrust_min, 1.0);  // thrust left on every stage: torque to turn the thrust back
  EXPECT_GE(x[I.idx_p + 2], origin.z() - 0.1);
}

}  // namespace
}  // namespace loong::scenario
