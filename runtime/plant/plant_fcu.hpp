#pragma once
// The simulated plant behind the FCU seam (fcu/fcu_link.hpp: "send a setpoint, read the FCU's
// state"), so the scenario runner drives the CVODE plant exactly as the runtime drives a wire
// link. Two simulated FCUs, chosen by the setpoint kind they take:
//   - kRotorThrust: the plant's rotors take the setpoint's thrusts directly
//     (Plant InputMode::kRotorThrust);
//   - kBodyRate: the rate-loop FCU model (body-rate PID + mixer, Plant InputMode::kBodyRate),
//     the interface every stock Betaflight and PX4 offers.
// The other kind is rejected (kRejectedUnsupported), a non-finite setpoint is rejected
// (kRejectedNonFinite) and a rotor count other than the airframe's is kRejectedShape. Nothing
// is clamped here: the plant applies its own thrust limits, so a rotor-thrust flight is the
// same to the bit as one that calls Plant::step itself.
//
// Time: update(now) integrates the plant tick by tick while a whole tick fits before `now`
// (sim_time_point(plant time + tick) <= now, half a tick of tolerance for the sum of ticks),
// with the setpoint in force; last_step() is the last tick's result. The simulated FCU is armed
// from reset() on (the vehicle starts in hover); request_disarm() only stops it taking setpoints.
#include <Eigen/Core>

#include "fcu/fcu_link.hpp"
#include "plant/plant.hpp"

namespace loong::plant {

// Seconds on a simulation clock as the links' time point (they take the caller's clock),
// rounded to the clock's nanosecond: k ticks of 10 ms are exactly k * 10 ms.
fcu::TimePoint sim_time_point(double seconds);
double sim_seconds(fcu::TimePoint t);

// The plant input mode of a simulated FCU that takes `kind`.
InputMode input_mode_for(fcu::SetpointKind kind);

// What the scenario runner flies through: an FCU link with the simulated plant behind it.
// PlantFcu here; SitlFcu (sitl_fcu.hpp) puts a real socket and the runtime's wire link between.
class SimulatedFcu : public fcu::FcuLink {
 public:
  // Resets the plant to `state` and brings the FCU to kArmed (the vehicle starts in hover).
  virtual void reset(const Eigen::VectorXd& state) = 0;
  // The last tick's result (status, true and measured state).
  virtual const PlantStep& last_step() const = 0;
  virtual const Plant& plant() const = 0;
};

class PlantFcu final : public SimulatedFcu {
 public:
  // config.input_mode is replaced by the one for `kind`. Throws like Plant's constructor.
  PlantFcu(fcu::SetpointKind kind, PlantConfig config,
           GeneratedModelFunctions model = defaultGeneratedModel());

  // Resets the plant (Plant::reset), armed, no setpoint yet: until the first one the plant
  // holds the reset's hold command (the state's thrusts, or zero rates at their collective).
  void reset(const Eigen::VectorXd& state) override;

  fcu::SetpointStatus send(const fcu::Setpoint& setpoint, fcu::TimePoint now) override;
  void update(fcu::TimePoint now) override;
  void request_arm(fcu::TimePoint now) override;
  void request_disarm(fcu::TimePoint now) override;
  void shutdown() override;
  const fcu::FcuState& state() const override { return state_; }
  const fcu::FcuLinkCounters& counters() const override { return counters_; }

  fcu::SetpointKind kind() const { return kind_; }
  // The last tick's result (status, true and measured state); before the first tick: the
  // reset state at time 0.
  const PlantStep& last_step() const override { return last_; }
  const Plant& plant() const override { return plant_; }
  // The plant command the setpoint in force maps to.
  const PlantCommand& command() const { return command_; }

 private:
  void report_state(fcu::TimePoint now);

  fcu::SetpointKind kind_;
  Plant plant_;
  PlantCommand command_;
  PlantStep last_;
  fcu::FcuState state_;
  fcu::FcuLinkCounters counters_;
};

}  // namespace loong::plant
