// The independent rigid-body plant (runtime/plant/rigid_body_plant.hpp, issue 16 item 6) against
// the generated C models of the checked-in airframes (two independent implementations of
// DESIGN.md's equations must agree to round-off at random states with unit quaternions; off the
// unit sphere the two extend R(q) differently, measured 6.98 relative), and its mismatch
// settings against closed-form expectations.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>

#include "airframe/airframe.hpp"
#include "loong_default_model.h"
#include "plant/rigid_body_plant.hpp"
#include "racer_5inch_model.h"

namespace loong::plant {
namespace {

using Fn = int (*)(const double* const*, double* const*, double*);

Eigen::VectorXd generated(Fn f, int work, const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
  Eigen::VectorXd xdot(x.size());
  std::vector<double> w(static_cast<std::size_t>(std::max(work, 1)));
  const double* in[2] = {x.data(), u.data()};
  double* out[1] = {xdot.data()};
  EXPECT_EQ(f(in, out, w.data()), 0);
  return xdot;
}

// A random flight state: position, attitude (unit quaternion times `q_scale`), velocity up to
// 30 m/s, body rates up to 8 rad/s, thrusts within the limits, progress.
void random_point(const models::QuadrotorParams& p, std::mt19937& rng, double q_scale,
                  Eigen::VectorXd& x, Eigen::VectorXd& u) {
  std::uniform_real_distribution<double> s(-1.0, 1.0), f01(0.0, 1.0);
  const int n = p.n_rotors();
  x.resize(15 + n);
  u.resize(n + 1);
  for (int i = 0; i < 3; ++i) x[i] = 50.0 * s(rng);
  Eigen::Quaterniond q(s(rng), s(rng), s(rng), s(rng));
  q.normalize();
  x.segment<4>(3) = q_scale * Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
  for (int i = 0; i < 3; ++i) x[7 + i] = 30.0 * s(rng);
  for (int i = 0; i < 3; ++i) x[10 + i] = 8.0 * s(rng);
  for (int i = 0; i < n; ++i) {
    const auto& r = p.rotors[static_cast<std::size_t>(i)];
    x[13 + i] = r.thrust_min + f01(rng) * (r.thrust_max - r.thrust_min);
    u[i] = 100.0 * s(rng);
  }
  x[13 + n] = 20.0 * f01(rng);
  x[14 + n] = 30.0 * f01(rng);
  u[n] = 40.0 * s(rng);
}

void expect_matches_generated(const models::QuadrotorParams& p, Fn f, int work) {
  const RigidBodyPlant plant(p);
  std::mt19937 rng(2026);
  double worst = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    Eigen::VectorXd x, u, mine;
    random_point(p, rng, 1.0, x, u);
    plant.derivative(x, u, mine);
    const Eigen::VectorXd ref = generated(f, work, x, u);
    for (int i = 0; i < x.size(); ++i)
      worst = std::max(worst, std::abs(mine[i] - ref[i]) / std::max(1.0, std::abs(ref[i])));
  }
  EXPECT_LE(worst, 1e-12) << p.name;
  std::printf("%s: largest relative difference to the generated model over 2000 states: %.2e\n",
              p.name.c_str(), worst);
}

TEST(RigidBodyPlant, EqualsTheGeneratedDefaultModel) {
  const auto p = airframe::load_airframe(LOONG_SOURCE_DIR "/airframes/default.yaml").params;
  expect_matches_generated(p, loong_default_f, LOONG_DEFAULT_F_WORK_SIZE);
}

TEST(RigidBodyPlant, EqualsTheGeneratedRacerModel) {
  const auto p = airframe::load_airframe(LOONG_SOURCE_DIR "/airframes/racer_5inch.yaml").params;
  expect_matches_generated(p, racer_5inch_f, RACER_5INCH_F_WORK_SIZE);
}

// Level hover of the nominal vehicle, then each mismatch alone against its closed form.
TEST(RigidBodyPlant, MismatchSettingsChangeTheVehicleAsStated) {
  const auto p = airframe::load_airframe(LOONG_SOURCE_DIR "/airframes/default.yaml").params;
  const int n = p.n_rotors();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(15 + n), u = Eigen::VectorXd::Zero(n + 1), xd, ad;
  x[3] = 1.0;
  x.segment(13, n).setConstant(p.mass * p.gravity / n);
  RigidBodyPlant(p).derivative(x, u, xd);
  EXPECT_NEAR(xd[9], 0.0, 1e-12) << "hover";

  PlantMismatch heavy;
  heavy.mass_scale = 1.25;
  RigidBodyPlant(p, heavy).derivative(x, u, xd);
  EXPECT_NEAR(xd[9], p.gravity / 1.25 - p.gravity, 1e-12);

  // Drag: v = (3, 0, 0) level -> a_x = -d_x * scale * 3.
  x[7] = 3.0;
  PlantMismatch draggy;
  draggy.drag_scale = 2.0;
  RigidBodyPlant(p, draggy).derivative(x, u, xd);
  EXPECT_NEAR(xd[7], -2.0 * p.drag.x() * 3.0, 1e-12);
  x[7] = 0.0;

  // Roll moment from rotor 0 alone: omega_x' scales with 1 / inertia_scale.x.
  x.segment(13, n).setZero();
  x[13] = 2.0;
  Eigen::VectorXd nominal;
  RigidBodyPlant(p).derivative(x, u, nominal);
  PlantMismatch wide;
  wide.inertia_scale = Eigen::Vector3d(2.0, 1.0, 1.0);
  RigidBodyPlant(p, wide).derivative(x, u, xd);
  ASSERT_GT(std::abs(nominal[10]), 1.0);
  EXPECT_NEAR(xd[10], nominal[10] / 2.0, 1e-12);
  EXPECT_NEAR(xd[11], nominal[11], 1e-12);

  // Motor lag: the acting thrust moves towards the commanded one at rate 1/tau.
  PlantMismatch lag;
  lag.motor_time_constant = 0.05;
  Eigen::VectorXd acting = Eigen::VectorXd::Constant(n, 1.0);
  RigidBodyPlant(p, lag).derivative_with_motor_lag(x, u, acting, xd, ad);
  EXPECT_NEAR(ad[0], (2.0 - 1.0) / 0.05, 1e-12);
  EXPECT_NEAR(ad[1], (0.0 - 1.0) / 0.05, 1e-12);
  // ... and the body feels the acting thrust, not the command: 4 N collective, level.
  EXPECT_NEAR(xd[9], 4.0 / p.mass - p.gravity, 1e-12);

  for (const PlantMismatch& bad :
       {PlantMismatch{.mass_scale = 0.0}, PlantMismatch{.drag_scale = -1.0},
        PlantMismatch{.motor_time_constant = std::nan("")},
        PlantMismatch{.inertia_scale = Eigen::Vector3d(1.0, 0.0, 1.0)}}) {
    EXPECT_THROW(RigidBodyPlant(p, bad), std::invalid_argument);
  }
}

}  // namespace
}  // namespace loong::plant
