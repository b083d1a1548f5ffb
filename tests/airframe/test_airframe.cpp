// Airframe files: the shipped ones load and are physically sound; every kind of bad input is
// rejected with the file, the key and the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "airframe/airframe.hpp"

namespace loong::airframe {
namespace {

const std::filesystem::path kDir = std::filesystem::path(LOONG_SOURCE_DIR) / "airframes";

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// Loads `text` and expects an AirframeError whose message has every one of `needles`.
void expect_rejected(const std::string& text, std::initializer_list<std::string> needles) {
  try {
    parse_airframe(text, "bad.yaml");
    ADD_FAILURE() << "accepted, expected an error mentioning " << *needles.begin();
  } catch (const AirframeError& e) {
    std::string msg = e.what();
    EXPECT_NE(msg.find("bad.yaml"), std::string::npos) << msg;
    for (const auto& n : needles)
      EXPECT_NE(msg.find(n), std::string::npos) << "'" << n << "' not in: " << msg;
  }
}

// The default file with one textual replacement.
std::string default_with(const std::string& from, const std::string& to) {
  std::string s = read(kDir / "default.yaml");
  auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(Airframe, DefaultFileEqualsThePapersPlatform) {
  Airframe a = load_airframe((kDir / "default.yaml").string());
  Airframe p = Airframe::paper_default();
  EXPECT_EQ(a.params.name, "loong_default");
  EXPECT_DOUBLE_EQ(a.params.mass, 1.55);
  EXPECT_LE((a.params.inertia - p.params.inertia).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LE((a.params.drag - p.params.drag).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LE((a.params.torque_map() - p.params.torque_map()).cwiseAbs().maxCoeff(), 1e-15);
  for (int i = 0; i < 4; ++i)
    EXPECT_DOUBLE_EQ(a.params.rotors[i].thrust_max, p.params.rotors[i].thrust_max);
  EXPECT_EQ(a.mpcc.horizon, 20);
  EXPECT_EQ(a.mpcc.corridor_stages, 10);
  EXPECT_DOUBLE_EQ(a.mpcc.dt, 0.03);
  EXPECT_DOUBLE_EQ(a.mpcc.weights.contour, 30000);
  EXPECT_DOUBLE_EQ(a.mpcc.weights.progress, 500);
  EXPECT_DOUBLE_EQ(a.limits.body_rate_max.z(), 0.3);
}

TEST(Airframe, EveryShippedFileLoadsAndCanHover) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kDir)) {
    if (e.path().extension() != ".yaml") continue;
    Airframe a = load_airframe(e.path().string());
    double lift = 0;
    for (const auto& r : a.params.rotors) lift += r.thrust_max;
    EXPECT_GT(lift, 1.2 * a.params.mass * a.params.gravity) << e.path();
    EXPECT_EQ(a.params.nx(), 15 + a.params.n_rotors());
    ++n;
  }
  EXPECT_GE(n, 3);
}

TEST(Airframe, HexarotorHasSixRotorsAndFullTorqueAuthority) {
  Airframe a = load_airframe((kDir / "hexa_heavy.yaml").string());
  EXPECT_EQ(a.params.n_rotors(), 6);
  Eigen::MatrixXd G(4, 6);
  G.row(0).setOnes();
  G.bottomRows(3) = a.params.torque_map();
  EXPECT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(G).rank(), 4);
}

TEST(AirframeErrors, MissingKey) {
  expect_rejected(default_with("mass: 1.55", "# no mass"), {"'mass'", "missing"});
}

TEST(AirframeErrors, WrongType) {
  expect_rejected(default_with("mass: 1.55", "mass: heavy"),
                  {"'mass'", "expected a number", "heavy"});
  expect_rejected(default_with("drag: [0.3, 0.3, 0.5]", "drag: [0.3, 0.3]"),
                  {"'drag'", "3 numbers"});
  expect_rejected(default_with("horizon: 20", "horizon: 20.5"), {"'mpcc.horizon'", "integer"});
}

TEST(AirframeErrors, NegativeMassNamesLine) {
  expect_rejected(default_with("mass: 1.55", "mass: -1.0"),
                  {"bad.yaml:3", "'mass'", "must be > 0"});
}

TEST(AirframeErrors, InertiaNotPositiveDefinite) {
  expect_rejected(default_with("inertia: [0.050, 0.053, 0.062]", "inertia: [0.050, -0.053, 0.062]"),
                  {"'inertia'", "positive definite"});
  expect_rejected(default_with("inertia: [0.050, 0.053, 0.062]",
                               "inertia: [[0.05, 0.1, 0], [0.1, 0.05, 0], [0, 0, 0.06]]"),
                  {"'inertia'", "positive definite"});
  expect_rejected(default_with("inertia: [0.050, 0.053, 0.062]",
                               "inertia: [[0.05, 0.01, 0], [0.0, 0.05, 0], [0, 0, 0.06]]"),
                  {"'inertia'", "symmetric"});
}

TEST(AirframeErrors, RotorsThatCannotYaw) {
  std::string s = read(kDir / "default.yaml");
  s = replace_all(s, "spin: ccw", "spin: cw");  // all spin one way: yaw = c * total thrust
  expect_rejected(s, {"'rotors'", "yaw"});
}

TEST(AirframeErrors, RotorsThatCannotLift) {
  std::string s = read(kDir / "default.yaml");
  s = replace_all(s, "thrust_max: 12.7875", "thrust_max: 3.0");
  expect_rejected(s, {"'rotors'", "cannot lift"});
}

TEST(AirframeErrors, CorridorStagesBeyondHorizon) {
  expect_rejected(default_with("corridor_stages: 10", "corridor_stages: 25"),
                  {"'mpcc.corridor_stages'", "G = 25", "N = 20"});
}

TEST(Airframe, IntegratorStepsDefaultsToOneAndIsRead) {
  EXPECT_EQ(load_airframe((kDir / "default.yaml").string()).mpcc.integrator_steps, 1);
  EXPECT_EQ(load_airframe((kDir / "quad_plus_7inch.yaml").string()).mpcc.integrator_steps, 2);
  EXPECT_EQ(load_airframe((kDir / "racer_5inch.yaml").string()).mpcc.integrator_steps, 2);
  const Airframe a = parse_airframe(
      default_with("integrator: euler", "integrator: euler\n  integrator_steps: 3"), "three.yaml");
  EXPECT_EQ(a.mpcc.integrator_steps, 3);
}

TEST(AirframeErrors, IntegratorStepsMustBeAPositiveInteger) {
  for (const char* bad : {"0", "-2", "17"}) {
    expect_rejected(default_with("integrator: euler",
                                 std::string("integrator: euler\n  integrator_steps: ") + bad),
                    {"'mpcc.integrator_steps'", "1..16"});
  }
  expect_rejected(default_with("integrator: euler", "integrator: euler\n  integrator_steps: 2.5"),
                  {"'mpcc.integrator_steps'", "expected an integer"});
  expect_rejected(default_with("integrator: euler", "integrator: euler\n  integrator_steps: two"),
                  {"'mpcc.integrator_steps'", "expected a number"});
}

TEST(AirframeErrors, UnknownKeyAndBadEnum) {
  expect_rejected(default_with("gravity: 9.81", "gravity: 9.81\nmasss: 2"),
                  {"'masss'", "unknown key"});
  expect_rejected(default_with("integrator: euler", "integrator: midpoint"),
                  {"'mpcc.integrator'", "euler or rk4"});
  expect_rejected(default_with("spin: cw,  thrust_min", "spin: left, thrust_min"),
                  {"'rotors[0].spin'", "cw or ccw"});
  expect_rejected(default_with("name: loong_default", "name: 2fast"), {"'name'", "C identifier"});
}

TEST(AirframeErrors, NotYamlOrEmptyOrMissingFile) {
  expect_rejected("mass: [1, 2", {"not valid YAML"});
  expect_rejected("", {"empty"});
  EXPECT_THROW(load_airframe("/nonexistent/x.yaml"), AirframeError);
}

// --- Hardening (issue 16) ----------------------------------------------------------------------

// A mapping as a key made the reader throw yaml-cpp's own bad-conversion exception.
TEST(AirframeErrors, NonScalarKeyIsAnAirframeError) {
  expect_rejected(default_with("gravity: 9.81", "gravity: 9.81\n? [a, b]\n: 1"),
                  {"bad.yaml:7", "'<top level>'", "keys must be plain names"});
  expect_rejected(default_with("  dt: 0.03", "  dt: 0.03\n  {x: 1}: 2"),
                  {"'mpcc'", "keys must be plain names"});
}

// yaml-cpp keeps both entries of a repeated key and lookups return the first one: the second
// value was silently ignored.
TEST(AirframeErrors, DuplicateKeyIsAnError) {
  expect_rejected(default_with("gravity: 9.81", "gravity: 9.81\nmass: 9.0"),
                  {"bad.yaml:7", "'mass'", "duplicate key"});
  expect_rejected(default_with("contour: 30000", "contour: 30000\n    contour: 1"),
                  {"'mpcc.weights.contour'", "duplicate key"});
  expect_rejected(default_with("spin: cw,  thrust_min", "spin: cw, spin: ccw, thrust_min"),
                  {"'rotors[0].spin'", "duplicate key"});
}

std::string rotor_ring(int n) {
  std::string s = "rotors:\n";
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * (i + 0.5) / n;
    s += "  - {position: [" + std::to_string(0.2 * std::cos(a)) + ", " +
         std::to_string(0.2 * std::sin(a)) + ", 0.0], spin: " + (i % 2 ? "ccw" : "cw") +
         ", thrust_min: 0.0, thrust_max: 10.0, torque_coeff: 0.02}\n";
  }
  return s;
}

std::string default_with_rotors(int n) {
  std::string s = read(kDir / "default.yaml");
  const auto a = s.find("rotors:");
  const auto b = s.find("limits:");
  return s.replace(a, b - a, rotor_ring(n));
}

// Each rotor is a state and an input of the generated model: the count is bounded.
TEST(AirframeErrors, RotorCountIsBounded) {
  EXPECT_EQ(parse_airframe(default_with_rotors(kMaxRotors), "ok.yaml").params.n_rotors(),
            kMaxRotors);
  expect_rejected(default_with_rotors(kMaxRotors + 1),
                  {"'rotors'", "17 rotors, at most 16 are supported"});
  expect_rejected(default_with_rotors(200), {"'rotors'", "200 rotors"});
}

TEST(AirframeErrors, NameLengthIsBounded) {
  const std::string ok(kMaxNameLength, 'a');
  EXPECT_EQ(
      parse_airframe(default_with("name: loong_default", "name: " + ok), "ok.yaml").params.name,
      ok);
  expect_rejected(default_with("name: loong_default", "name: " + std::string(1000, 'a')),
                  {"bad.yaml:2", "'name'", "1000 characters, at most 64"});
}

TEST(AirframeErrors, OverflowingAndHugeNumbers) {
  expect_rejected(default_with("mass: 1.55", "mass: 1e400"),
                  {"bad.yaml:3", "'mass'", "number '1e400' is out of range"});
  expect_rejected(default_with("mass: 1.55", "mass: .inf"), {"'mass'", "must be finite"});
  expect_rejected(default_with("mass: 1.55", "mass: .nan"), {"'mass'", "must be finite"});
  // Finite but beyond any airframe: the model's products would overflow.
  expect_rejected(default_with("drag: [0.3, 0.3, 0.5]", "drag: [0.3, 1e300, 0.5]"),
                  {"'drag[1]'", "exceeds the supported 1e+12"});
}

TEST(AirframeErrors, FileSizeIsBounded) {
  const std::string big = read(kDir / "default.yaml") + "# " + std::string(kMaxFileBytes, 'x');
  expect_rejected(big, {"bytes, an airframe file is at most 1048576 bytes"});
}

// Optional constraint keys: absent in the shipped files (no constraint), read when given.
TEST(Airframe, ConstraintKeysAreOptionalAndRead) {
  const Airframe d = load_airframe((kDir / "default.yaml").string());
  EXPECT_FALSE(d.limits.has_collective_thrust);
  EXPECT_FALSE(d.limits.has_tilt_max);
  const Airframe a = parse_airframe(
      default_with("limits:\n", "limits:\n  collective_thrust: [2.5, 30]\n  tilt_max_deg: 55\n"),
      "c.yaml");
  EXPECT_TRUE(a.limits.has_collective_thrust);
  EXPECT_EQ(a.limits.collective_thrust_min, 2.5);
  EXPECT_EQ(a.limits.collective_thrust_max, 30.0);
  EXPECT_TRUE(a.limits.has_tilt_max);
  EXPECT_EQ(a.limits.tilt_max_deg, 55.0);
}

TEST(AirframeErrors, ConstraintKeysAreChecked) {
  auto with = [](const std::string& line) {
    return default_with("limits:\n", "limits:\n  " + line + "\n");
  };
  // "limits:" is line 17 of default.yaml: the inserted key is on line 18.
  expect_rejected(with("collective_thrust: 5"),
                  {"bad.yaml:18", "'limits.collective_thrust'", "2 numbers"});
  expect_rejected(with("collective_thrust: [1, 2, 3]"),
                  {"'limits.collective_thrust'", "2 numbers"});
  expect_rejected(with("collective_thrust: [-1, 30]"),
                  {"bad.yaml:18", "'limits.collective_thrust'", "min must be >= 0"});
  expect_rejected(with("collective_thrust: [20, 20]"),
                  {"'limits.collective_thrust'", "max must be > min"});
  expect_rejected(with("collective_thrust: [10, 30]"),
                  {"bad.yaml:18", "'limits.collective_thrust'", "hover value gravity = 9.81"});
  expect_rejected(with("collective_thrust: [1, .nan]"),
                  {"'limits.collective_thrust[1]'", "finite"});
  expect_rejected(with("collective_thrust: [34, 40]"),
                  {"'limits.collective_thrust'", "hover value"});
  expect_rejected(with("tilt_max_deg: 0"), {"bad.yaml:18", "'limits.tilt_max_deg'", "(0, 180)"});
  expect_rejected(with("tilt_max_deg: 180"), {"'limits.tilt_max_deg'", "(0, 180)"});
  expect_rejected(with("tilt_max_deg: forty"), {"'limits.tilt_max_deg'", "expected a number"});
  expect_rejected(with("tilt_max: 40"), {"'limits.tilt_max'", "unknown key"});
  expect_rejected(with("tilt_max_deg: 40\n  tilt_max_deg: 50"),
                  {"'limits.tilt_max_deg'", "duplicate key"});
}

}  // namespace
}  // namespace loong::airframe
