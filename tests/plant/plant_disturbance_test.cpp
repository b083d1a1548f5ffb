// Disturbances: estimate-noise statistics, constant wind drift in closed form, gust statistics.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "plant/gust_wind.hpp"
#include "plant/plant.hpp"
#include "plant/state_noise.hpp"
#include "plant_test_support.hpp"

namespace loong::plant {
namespace {

struct Stats {
  double mean = 0.0;
  double std = 0.0;
};

Stats stats(const std::vector<double>& s) {
  Stats r;
  for (double v : s) r.mean += v;
  r.mean /= static_cast<double>(s.size());
  for (double v : s) r.std += (v - r.mean) * (v - r.mean);
  r.std = std::sqrt(r.std / static_cast<double>(s.size() - 1));
  return r;
}

// Mean within 5 standard errors, std within 5 % (N = 20000 gives a 0.5 % standard error).
void expectMatches(const std::vector<double>& s, double sigma, const char* what) {
  const Stats r = stats(s);
  const double n = static_cast<double>(s.size());
  EXPECT_NEAR(r.mean, 0.0, 5.0 * sigma / std::sqrt(n)) << what;
  EXPECT_NEAR(r.std, sigma, 0.05 * sigma) << what;
}

TEST(PlantNoise, MeasurementErrorsHaveTheConfiguredMeanAndStd) {
  NoiseConfig cfg;
  cfg.position_std = 0.1;
  cfg.velocity_std = 0.2;
  cfg.attitude_std = 0.03;
  cfg.rate_std = 0.5;
  cfg.seed = 7;
  StateNoise noise(cfg);
  Eigen::VectorXd x = test::restState(3.0);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0, 1, 1).normalized()));
  x.segment<4>(3) << q.w(), q.x(), q.y(), q.z();
  std::vector<std::vector<double>> err(12);
  for (int k = 0; k < 20000; ++k) {
    const Eigen::VectorXd m = noise.measure(x);
    for (int i = 0; i < 3; ++i) {
      err[static_cast<size_t>(i)].push_back(m[i] - x[i]);
      err[static_cast<size_t>(3 + i)].push_back(m[7 + i] - x[7 + i]);
      err[static_cast<size_t>(6 + i)].push_back(m[10 + i] - x[10 + i]);
    }
    const Eigen::Quaterniond qm(m[3], m[4], m[5], m[6]);
    ASSERT_NEAR(qm.norm(), 1.0, 1e-12);
    const Eigen::AngleAxisd d(q.conjugate() * qm);  // body-frame error rotation
    const Eigen::Vector3d dtheta = d.angle() * d.axis();
    for (int i = 0; i < 3; ++i) err[static_cast<size_t>(9 + i)].push_back(dtheta[i]);
    ASSERT_EQ(m.tail(6), x.tail(6));  // thrust and progress states are not perturbed
  }
  for (int i = 0; i < 3; ++i) {
    expectMatches(err[static_cast<size_t>(i)], cfg.position_std, "position");
    expectMatches(err[static_cast<size_t>(3 + i)], cfg.velocity_std, "velocity");
    expectMatches(err[static_cast<size_t>(6 + i)], cfg.rate_std, "rate");
    expectMatches(err[static_cast<size_t>(9 + i)], cfg.attitude_std, "attitude");
  }
}

TEST(PlantNoise, PlantMeasurementsAreSeededAndLeaveTheTrueStateAlone) {
  PlantConfig cfg;
  cfg.noise.position_std = 0.05;
  cfg.noise.seed = 11;
  Plant a(cfg), b(cfg);
  cfg.noise.seed = 12;
  Plant c(cfg);
  Plant clean(PlantConfig{});
  const Eigen::VectorXd x0 = test::restState(test::hoverThrust() * 1.02);
  for (Plant* p : {&a, &b, &c, &clean}) p->reset(x0);
  for (int k = 0; k < 5; ++k) {
    const PlantCommand u = test::thrustCommand(test::hoverThrust() * 1.02);
    const PlantStep sa = a.step(u), sb = b.step(u), sc = c.step(u), s0 = clean.step(u);
    EXPECT_EQ(sa.measured_state, sb.measured_state);
    EXPECT_GT((sa.measured_state - sc.measured_state).norm(), 1e-4);
    EXPECT_EQ(sa.true_state, s0.true_state);
    EXPECT_EQ(s0.measured_state, s0.true_state);
    EXPECT_GT((sa.measured_state - sa.true_state).norm(), 1e-4);
  }
}

TEST(PlantWind, ConstantWindGivesTheAnalyticDriftVelocity) {
  const auto params = test::defaultParams();
  PlantConfig cfg = test::closedFormConfig();
  cfg.wind.mean = Eigen::Vector3d(3.0, -2.0, 1.0);
  Plant plant(cfg);
  plant.reset(test::restState(test::hoverThrust()));
  for (int k = 1; k <= 300; ++k) {
    const PlantStep s = plant.step(test::thrustCommand(test::hoverThrust()));
    ASSERT_EQ(s.status, PlantStatus::kOk) << s.message;
    EXPECT_EQ(s.wind, cfg.wind.mean);
    const double t = s.time;
    // Level and thrust-balanced: v' = -D (v - v_wind), so v -> v_wind (the terminal drift).
    for (int i = 0; i < 3; ++i) {
      const double d = params.drag[i], w = cfg.wind.mean[i];
      const double e = std::exp(-d * t);
      EXPECT_NEAR(s.true_state[7 + i], w * (1.0 - e), 1e-9) << i << " " << t;
      EXPECT_NEAR(s.true_state[i], w * (t - (1.0 - e) / d), 1e-9) << i << " " << t;
    }
  }
  // After 3 s the z axis (d = 0.5) is within e^{-1.5} of the wind.
  EXPECT_NEAR(plant.state()[9], 1.0 * (1.0 - std::exp(-1.5)), 1e-9);
}

TEST(PlantWind, GustIsStationaryWithTheConfiguredStdAndCorrelation) {
  WindConfig cfg;
  cfg.mean = Eigen::Vector3d(1.0, 0.0, -0.5);
  cfg.gust_std = Eigen::Vector3d(0.8, 0.4, 0.2);
  cfg.gust_time_constant = 0.05;
  cfg.seed = 5;
  const double tick = 0.01;
  GustWind wind(cfg, tick);
  const int n = 40000;
  std::vector<std::vector<double>> g(3);
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < 3; ++i)
      g[static_cast<size_t>(i)].push_back(wind.velocity()[i] - cfg.mean[i]);
    wind.advance();
  }
  const double a = std::exp(-tick / cfg.gust_time_constant);
  for (int i = 0; i < 3; ++i) {
    const auto& s = g[static_cast<size_t>(i)];
    const Stats r = stats(s);
    // Correlated samples: effective count n (1 - a) / (1 + a) ~ 3600.
    EXPECT_NEAR(r.mean, 0.0, 0.1 * cfg.gust_std[i]);
    EXPECT_NEAR(r.std, cfg.gust_std[i], 0.06 * cfg.gust_std[i]);
    double c1 = 0.0;
    for (int k = 0; k + 1 < n; ++k)
      c1 += (s[static_cast<size_t>(k)] - r.mean) * (s[static_cast<size_t>(k + 1)] - r.mean);
    c1 /= (n - 1) * r.std * r.std;
    EXPECT_NEAR(c1, a, 0.03);  // lag-one autocorrelation of the Gauss-Markov process
  }
}

}  // namespace
}  // namespace loong::plant
