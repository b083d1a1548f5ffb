// Actuation: first-order motor lag, thrust limits and command delay.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "plant/plant.hpp"
#include "plant_test_support.hpp"

namespace loong::plant {
namespace {

using test::defaultParams;

TEST(PlantActuation, MotorLagStepResponseIsFirstOrder) {
  PlantConfig config = test::closedFormConfig();
  config.motor_time_constant = 0.04;
  Plant plant(config);
  plant.reset(test::restState(0.0));
  const double f_cmd = 6.0;
  for (int k = 1; k <= 50; ++k) {
    const PlantStep s = plant.step(test::thrustCommand(f_cmd));
    ASSERT_EQ(s.status, PlantStatus::kOk) << s.message;
    const double t = k * plant.tick();
    const double expected = f_cmd * (1.0 - std::exp(-t / config.motor_time_constant));
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(s.true_state[13 + i], expected, 1e-9) << t;
  }
}

TEST(PlantActuation, CommandAboveThrustMaxYieldsExactlyThrustMax) {
  const double f_max = defaultParams().rotors[0].thrust_max;
  Plant plant(PlantConfig{});
  plant.reset(test::restState(test::hoverThrust()));
  PlantStep s = plant.step(test::thrustCommand(2.0 * f_max));
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(s.true_state[13 + i], f_max);
    EXPECT_EQ(s.thrust_command[i], f_max);
  }
  s = plant.step(test::thrustCommand(-3.0));
  for (int i = 0; i < 4; ++i) EXPECT_EQ(s.true_state[13 + i], defaultParams().rotors[0].thrust_min);
}

TEST(PlantActuation, MotorLagTracksTheClampedCommandAndNeverExceedsThrustMax) {
  const double f_max = defaultParams().rotors[0].thrust_max;
  PlantConfig config = test::closedFormConfig();
  config.motor_time_constant = 0.05;
  Plant plant(config);
  const double f0 = 0.5 * f_max;
  plant.reset(test::restState(f0));
  for (int k = 1; k <= 100; ++k) {
    const PlantStep s = plant.step(test::thrustCommand(2.0 * f_max));
    const double t = k * plant.tick();
    // Tracking the clamped command f_max, not 2 f_max.
    const double expected = f_max - (f_max - f0) * std::exp(-t / config.motor_time_constant);
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(s.true_state[13 + i], expected, 1e-9) << t;
      EXPECT_LE(s.true_state[13 + i], f_max);
    }
  }
}

TEST(PlantActuation, DelayShiftsTheResponseByExactlyKTicks) {
  const int delay = 3;
  PlantConfig delayed_config;
  delayed_config.command_delay_ticks = delay;
  Plant delayed(delayed_config);
  Plant direct(PlantConfig{});
  const Eigen::VectorXd x0 = test::restState(test::hoverThrust());
  delayed.reset(x0);
  direct.reset(x0);
  // A command sequence that excites every axis.
  std::vector<PlantCommand> commands;
  for (int k = 0; k < 20; ++k) {
    PlantCommand c = test::thrustCommand(test::hoverThrust());
    for (int i = 0; i < 4; ++i) c.rotor_thrusts[i] += 0.3 * std::sin(0.7 * k + 1.3 * i);
    commands.push_back(c);
  }
  // The delayed plant applies the hold command (the reset thrusts) for its first `delay` ticks.
  for (int k = 0; k < delay; ++k) direct.step(test::thrustCommand(test::hoverThrust()));
  for (int k = 0; k + delay < static_cast<int>(commands.size()); ++k) {
    const PlantStep d = delayed.step(commands[static_cast<size_t>(k)]);
    if (k < delay) {
      EXPECT_LT((d.true_state - x0).cwiseAbs().maxCoeff(), 1e-12) << "moved before delay " << k;
      continue;
    }
    const PlantStep r = direct.step(commands[static_cast<size_t>(k - delay)]);
    EXPECT_LT((d.true_state - r.true_state).cwiseAbs().maxCoeff(), 1e-12) << k;
  }
  // ... and the response is there: the state moved away from hover.
  EXPECT_GT((delayed.state() - x0).cwiseAbs().maxCoeff(), 1e-3);
}

}  // namespace
}  // namespace loong::plant
