#pragma once
// Airframe files (YAML): the physical platform, its limits and the MPCC settings from which a
// solver is generated. Every key, its unit and its checks are documented in README.md
// ("Airframe file"); airframes/default.yaml is the paper's platform.
//
// Loading is strict: a missing key, a wrong type, an unknown key, an impossible value (negative
// mass, inertia not positive definite, rotors that cannot lift the vehicle or produce a torque
// about every axis, G > N, ...) throws AirframeError naming the file, the key and the reason.
#include <Eigen/Dense>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "models/quadrotor.hpp"

namespace loong::airframe {

// Most sub-steps of the integration scheme per MPCC stage (mpcc.integrator_steps): the
// airframe parser, the OCP, the discretisation and validate's suggestion all keep to it.
inline constexpr int kMaxIntegratorSteps = 16;
// Bounds on what drives the size of the generated code and of the reader's work: rotors (each
// adds a state and an input to the generated model), the name (prefix of every symbol), the file
// itself, and the magnitude of any number (no physical quantity of an airframe comes near it;
// beyond, products in the model overflow).
inline constexpr int kMaxRotors = 16;
inline constexpr std::size_t kMaxNameLength = 64;
inline constexpr std::size_t kMaxFileBytes = 1 << 20;
inline constexpr double kMaxMagnitude = 1e12;

struct AirframeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class Integrator { Euler, RK4 };

struct Limits {
  Eigen::Vector3d body_rate_max{10.0, 10.0, 0.3};  // rad/s, symmetric bounds
  double thrust_rate_max = 200.0;                  // N/s per rotor, symmetric
  double progress_speed_max = 50.0;                // m/s (v_theta upper bound; lower bound 0)
  double progress_accel_max = 60.0;                // m/s^2, symmetric
  // Optional (absent: no such constraint, the generated solver is as without the key).
  // Mass-normalised collective thrust sum(f) / m in [min, max] on every stage 1..N (a hard
  // general constraint of the OCP).
  bool has_collective_thrust = false;
  double collective_thrust_min = 0.0, collective_thrust_max = 0.0;  // m/s^2
  // Tilt (angle between body z and world z) at most tilt_max on stages 1..N (soft rows: the
  // octagon inscribed in the tilt disc of (q_x, q_y), generator/ocp/quadrotor_mpcc.cpp).
  bool has_tilt_max = false;
  double tilt_max_deg = 0.0;  // degrees, in (0, 180)
};

struct Weights {
  double contour = 30000.0;                  // q_c, 1/m^2
  double lag = 1000.0;                       // q_l, 1/m^2
  double progress = 500.0;                   // mu, s/m (reward on v_theta)
  Eigen::Vector3d body_rate{1.0, 1.0, 1.0};  // Q_w, s^2/rad^2
  double thrust_rate = 0.01;                 // R_df, s^2/N^2
  double progress_accel = 0.01;              // R_dv, s^4/m^2
};

struct MpccSettings {
  int horizon = 20;          // N
  double dt = 0.03;          // s
  int corridor_stages = 10;  // G
  int corridor_rows = 16;    // m_max
  Integrator integrator = Integrator::Euler;
  int integrator_steps =
      1;  // sub-steps of the scheme per stage (h = dt / steps), 1..kMaxIntegratorSteps
  Weights weights;
};

struct Airframe {
  models::QuadrotorParams params;
  Limits limits;
  MpccSettings mpcc;
  std::string source = "<built-in>";  // the file it came from

  // The paper's platform with our documented choices for what the paper does not give; equal to
  // airframes/default.yaml.
  static Airframe paper_default();
};

Airframe load_airframe(const std::string& path);
// The same from YAML text; `origin` names it in error messages.
Airframe parse_airframe(const std::string& yaml_text, const std::string& origin);

// Checks the physical and MPCC consistency of an airframe (run by the loaders).
void validate(const Airframe& a);

}  // namespace loong::airframe
