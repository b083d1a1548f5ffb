// Bad input is rejected with a message; CVODE failure is reported and the state held.
#include <gtest/gtest.h>

#include <stdexcept>

#include "plant/plant.hpp"
#include "plant_test_support.hpp"

namespace loong::plant {
namespace {

TEST(PlantFailure, IntegrationFailureIsReportedAndTheStateHeld) {
  PlantConfig cfg;
  cfg.cvode.max_steps = 1;  // CVODE cannot cross a 10 ms tick in one step: CV_TOO_MUCH_WORK
  Plant plant(cfg);
  Eigen::VectorXd x0 = test::restState(test::hoverThrust());
  x0[10] = 3.0;
  plant.reset(x0);
  const PlantStep s = plant.step(test::thrustCommand(2.0));
  EXPECT_EQ(s.status, PlantStatus::kIntegrationFailed);
  EXPECT_NE(s.message.find("CV_TOO_MUCH_WORK"), std::string::npos) << s.message;
  EXPECT_EQ(s.true_state, x0);
  EXPECT_TRUE(s.measured_state.allFinite());
  EXPECT_EQ(s.time, 0.0);
  EXPECT_EQ(plant.state(), x0);
}

TEST(PlantFailure, BadInputThrowsWithAMessage) {
  Plant plant(PlantConfig{});
  EXPECT_THROW(plant.step(test::thrustCommand(1.0)), std::invalid_argument);  // no reset
  EXPECT_THROW(plant.reset(Eigen::VectorXd::Zero(5)), std::invalid_argument);
  Eigen::VectorXd zero_q = test::restState(1.0);
  zero_q[3] = 0.0;
  EXPECT_THROW(plant.reset(zero_q), std::invalid_argument);
  Eigen::VectorXd nan_state = test::restState(1.0);
  nan_state[0] = std::nan("");
  EXPECT_THROW(plant.reset(nan_state), std::invalid_argument);
  plant.reset(test::restState(1.0));
  PlantCommand wrong;
  wrong.rotor_thrusts = Eigen::VectorXd::Ones(3);
  try {
    plant.step(wrong);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rotor_thrusts"), std::string::npos) << e.what();
  }
  PlantCommand nan_cmd = test::thrustCommand(1.0);
  nan_cmd.rotor_thrusts[2] = std::nan("");
  EXPECT_THROW(plant.step(nan_cmd), std::invalid_argument);

  PlantConfig bad;
  bad.input_mode = InputMode::kBodyRate;
  bad.rate_loop.inner_rate_hz = 250.0;  // not a multiple of 100 Hz
  EXPECT_THROW(Plant{bad}, std::invalid_argument);
  bad = PlantConfig{};
  bad.command_delay_ticks = -1;
  EXPECT_THROW(Plant{bad}, std::invalid_argument);
  bad = PlantConfig{};
  bad.motor_time_constant = -0.1;
  EXPECT_THROW(Plant{bad}, std::invalid_argument);
  bad = PlantConfig{};
  bad.params.rotors.pop_back();  // 3 rotors do not match the 4-rotor generated model
  EXPECT_THROW(Plant{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace loong::plant
