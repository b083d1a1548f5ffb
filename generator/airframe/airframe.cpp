#include "airframe/airframe.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace loong::airframe {
namespace {

// Reads typed values out of a YAML tree, naming file, line and key path in every error.
class Reader {
 public:
  explicit Reader(std::string origin) : origin_(std::move(origin)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& why) const {
    std::string where = origin_;
    if (at && at.Mark().line >= 0) where += fmt::format(":{}", at.Mark().line + 1);
    throw AirframeError(fmt::format("{}: key '{}': {}", where, key, why));
  }

  // The child `key` of map `m` (full key path `path`), which must exist.
  YAML::Node child(const YAML::Node& m, const std::string& key, const std::string& path) const {
    if (!m.IsMap()) fail(m, path, "expected a mapping");
    YAML::Node c = m[key];
    if (!c) fail(m, path, "missing");
    return c;
  }

  // Every key of mapping `m` is a plain scalar, allowed here and given once (yaml-cpp keeps both
  // entries of a repeated key and lookups return the first: the second would be ignored).
  void only_keys(const YAML::Node& m, const std::set<std::string>& allowed,
                 const std::string& path) const {
    const std::string self = path.empty() ? "<top level>" : path;
    if (!m.IsMap()) fail(m, self, "expected a mapping");
    std::set<std::string> seen;
    for (const auto& kv : m) {
      if (!kv.first.IsScalar()) fail(kv.first, self, "keys must be plain names");
      const std::string k = kv.first.Scalar();
      const std::string full = path.empty() ? k : path + "." + k;
      if (!allowed.count(k)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, full, fmt::format("unknown key (allowed here: {})", list));
      }
      if (!seen.insert(k).second) fail(kv.first, full, "duplicate key");
    }
  }

  double number(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(n, path, "expected a number");
    double v;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      // A decimal number beyond the double range (1e400) fails the conversion: say so.
      const std::string& t = n.Scalar();
      char* end = nullptr;
      errno = 0;
      const double d = std::strtod(t.c_str(), &end);
      if (errno == ERANGE && std::isinf(d) && !t.empty() && end == t.c_str() + t.size())
        fail(n, path, fmt::format("number '{}' is out of range", t));
      fail(n, path, fmt::format("expected a number, got '{}'", t));
    }
    if (!std::isfinite(v)) fail(n, path, "must be finite");
    if (std::fabs(v) > kMaxMagnitude)
      fail(n, path, fmt::format("magnitude {} exceeds the supported {:g}", v, kMaxMagnitude));
    return v;
  }

  int integer(const YAML::Node& n, const std::string& path) const {
    double v = number(n, path);
    if (v != std::trunc(v) || std::fabs(v) > 1e6)
      fail(n, path, fmt::format("expected an integer, got {}", v));
    return static_cast<int>(v);
  }

  std::string text(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(n, path, "expected a string");
    return n.Scalar();
  }

  Eigen::Vector3d vec3(const YAML::Node& n, const std::string& path) const {
    if (!n.IsSequence() || n.size() != 3) fail(n, path, "expected a list of 3 numbers");
    return {number(n[0], path + "[0]"), number(n[1], path + "[1]"), number(n[2], path + "[2]")};
  }

  double positive(const YAML::Node& n, const std::string& path) const {
    double v = number(n, path);
    if (!(v > 0)) fail(n, path, fmt::format("must be > 0, got {}", v));
    return v;
  }

  double nonnegative(const YAML::Node& n, const std::string& path) const {
    double v = number(n, path);
    if (v < 0) fail(n, path, fmt::format("must be >= 0, got {}", v));
    return v;
  }

  const std::string& origin() const { return origin_; }

 private:
  std::string origin_;
};

bool is_c_identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

models::Rotor read_rotor(const Reader& r, const YAML::Node& n, const std::string& path) {
  r.only_keys(n, {"position", "spin", "thrust_min", "thrust_max", "torque_coeff"}, path);
  models::Rotor rotor;
  rotor.position = r.vec3(r.child(n, "position", path + ".position"), path + ".position");
  std::string spin = r.text(r.child(n, "spin", path + ".spin"), path + ".spin");
  if (spin == "cw") {
    rotor.spin = models::Spin::Clockwise;
  } else if (spin == "ccw") {
    rotor.spin = models::Spin::CounterClockwise;
  } else {
    r.fail(n["spin"], path + ".spin", fmt::format("expected cw or ccw, got '{}'", spin));
  }
  rotor.thrust_min =
      r.nonnegative(r.child(n, "thrust_min", path + ".thrust_min"), path + ".thrust_min");
  rotor.thrust_max =
      r.positive(r.child(n, "thrust_max", path + ".thrust_max"), path + ".thrust_max");
  if (rotor.thrust_max <= rotor.thrust_min) {
    r.fail(n["thrust_max"], path + ".thrust_max",
           fmt::format("must exceed thrust_min ({} <= {})", rotor.thrust_max, rotor.thrust_min));
  }
  rotor.torque_coeff =
      r.positive(r.child(n, "torque_coeff", path + ".torque_coeff"), path + ".torque_coeff");
  return rotor;
}

Eigen::Matrix3d read_inertia(const Reader& r, const YAML::Node& n) {
  if (n.IsSequence() && n.size() == 3 && n[0].IsScalar()) return r.vec3(n, "inertia").asDiagonal();
  if (n.IsSequence() && n.size() == 3) {
    Eigen::Matrix3d J;
    for (int i = 0; i < 3; ++i) J.row(i) = r.vec3(n[i], fmt::format("inertia[{}]", i)).transpose();
    return J;
  }
  r.fail(n, "inertia", "expected [Jxx, Jyy, Jzz] or a 3x3 nested list");
}

}  // namespace

Airframe Airframe::paper_default() {
  Airframe a;
  a.params = models::QuadrotorParams::paper_default();
  return a;
}

namespace {

Airframe read_airframe(const std::string& yaml_text, const std::string& origin) {
  Reader r(origin);
  if (yaml_text.size() > kMaxFileBytes)
    throw AirframeError(fmt::format("{}: {} bytes, an airframe file is at most {} bytes", origin,
                                    yaml_text.size(), kMaxFileBytes));
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw AirframeError(fmt::format("{}:{}: not valid YAML: {}", origin, e.mark.line + 1, e.msg));
  }
  if (!root || root.IsNull()) throw AirframeError(fmt::format("{}: the file is empty", origin));
  r.only_keys(root, {"name", "mass", "inertia", "drag", "gravity", "rotors", "limits", "mpcc"}, "");
  Airframe a;
  a.source = origin;
  auto& P = a.params;
  P.name = r.text(r.child(root, "name", "name"), "name");
  if (P.name.size() > kMaxNameLength)
    r.fail(root["name"], "name",
           fmt::format("{} characters, at most {} (it prefixes every generated symbol)",
                       P.name.size(), kMaxNameLength));
  if (!is_c_identifier(P.name))
    r.fail(root["name"], "name",
           fmt::format("'{}' is not a C identifier (it prefixes every generated symbol)", P.name));
  P.mass = r.positive(r.child(root, "mass", "mass"), "mass");
  P.inertia = read_inertia(r, r.child(root, "inertia", "inertia"));
  P.drag = r.vec3(r.child(root, "drag", "drag"), "drag");
  for (int i = 0; i < 3; ++i)
    if (P.drag[i] < 0)
      r.fail(root["drag"], "drag", fmt::format("coefficient {} is negative ({})", i, P.drag[i]));
  P.gravity = r.positive(r.child(root, "gravity", "gravity"), "gravity");

  YAML::Node rotors = r.child(root, "rotors", "rotors");
  if (!rotors.IsSequence() || rotors.size() == 0)
    r.fail(rotors, "rotors", "expected a non-empty list of rotors");
  if (rotors.size() > static_cast<std::size_t>(kMaxRotors))
    r.fail(rotors, "rotors",
           fmt::format("{} rotors, at most {} are supported (each one is an input of the "
                       "generated model)",
                       rotors.size(), kMaxRotors));
  P.rotors.clear();
  for (std::size_t i = 0; i < rotors.size(); ++i)
    P.rotors.push_back(read_rotor(r, rotors[i], fmt::format("rotors[{}]", i)));

  YAML::Node lim = r.child(root, "limits", "limits");
  r.only_keys(lim,
              {"body_rate_max", "thrust_rate_max", "progress_speed_max", "progress_accel_max",
               "collective_thrust", "tilt_max_deg"},
              "limits");
  a.limits.body_rate_max =
      r.vec3(r.child(lim, "body_rate_max", "limits.body_rate_max"), "limits.body_rate_max");
  for (int i = 0; i < 3; ++i)
    if (!(a.limits.body_rate_max[i] > 0))
      r.fail(lim["body_rate_max"], "limits.body_rate_max", "every entry must be > 0");
  a.limits.thrust_rate_max = r.positive(r.child(lim, "thrust_rate_max", "limits.thrust_rate_max"),
                                        "limits.thrust_rate_max");
  a.limits.progress_speed_max = r.positive(
      r.child(lim, "progress_speed_max", "limits.progress_speed_max"), "limits.progress_speed_max");
  a.limits.progress_accel_max = r.positive(
      r.child(lim, "progress_accel_max", "limits.progress_accel_max"), "limits.progress_accel_max");
  // Optional constraints (README "Airframe file"): read here, checked against the rotors below.
  if (YAML::Node ct = lim["collective_thrust"]) {
    if (!ct.IsSequence() || ct.size() != 2)
      r.fail(ct, "limits.collective_thrust", "expected a list of 2 numbers [min, max] in m/s^2");
    const double lo = r.number(ct[0], "limits.collective_thrust[0]");
    const double hi = r.number(ct[1], "limits.collective_thrust[1]");
    if (!(lo >= 0.0))
      r.fail(ct, "limits.collective_thrust", fmt::format("min must be >= 0, got {}", lo));
    if (!(hi > lo))
      r.fail(ct, "limits.collective_thrust",
             fmt::format("max must be > min, got [{}, {}]", lo, hi));
    a.limits.has_collective_thrust = true;
    a.limits.collective_thrust_min = lo;
    a.limits.collective_thrust_max = hi;
  }
  if (YAML::Node tm = lim["tilt_max_deg"]) {
    const double v = r.number(tm, "limits.tilt_max_deg");
    if (!(v > 0.0 && v < 180.0))
      r.fail(tm, "limits.tilt_max_deg", fmt::format("must be in (0, 180) degrees, got {}", v));
    a.limits.has_tilt_max = true;
    a.limits.tilt_max_deg = v;
  }

  YAML::Node mp = r.child(root, "mpcc", "mpcc");
  r.only_keys(mp,
              {"horizon", "dt", "corridor_stages", "corridor_rows", "integrator",
               "integrator_steps", "weights"},
              "mpcc");
  auto& M = a.mpcc;
  M.horizon = r.integer(r.child(mp, "horizon", "mpcc.horizon"), "mpcc.horizon");
  if (M.horizon < 1 || M.horizon > 200)
    r.fail(mp["horizon"], "mpcc.horizon", fmt::format("must be in 1..200, got {}", M.horizon));
  M.dt = r.positive(r.child(mp, "dt", "mpcc.dt"), "mpcc.dt");
  M.corridor_stages =
      r.integer(r.child(mp, "corridor_stages", "mpcc.corridor_stages"), "mpcc.corridor_stages");
  if (M.corridor_stages < 0 || M.corridor_stages > M.horizon) {
    r.fail(mp["corridor_stages"], "mpcc.corridor_stages",
           fmt::format("G = {} must be in 0..N = {}", M.corridor_stages, M.horizon));
  }
  M.corridor_rows =
      r.integer(r.child(mp, "corridor_rows", "mpcc.corridor_rows"), "mpcc.corridor_rows");
  if (M.corridor_rows < 0 || M.corridor_rows > 64)
    r.fail(mp["corridor_rows"], "mpcc.corridor_rows", "must be in 0..64");
  std::string integ = r.text(r.child(mp, "integrator", "mpcc.integrator"), "mpcc.integrator");
  if (integ == "euler") {
    M.integrator = Integrator::Euler;
  } else if (integ == "rk4") {
    M.integrator = Integrator::RK4;
  } else {
    r.fail(mp["integrator"], "mpcc.integrator",
           fmt::format("expected euler or rk4, got '{}'", integ));
  }
  // Optional: sub-steps of the scheme per stage (an agile airframe needs them for RK4 to stay
  // within 1e-7 of the exact flow at the MPCC's dt).
  if (YAML::Node steps = mp["integrator_steps"]) {
    M.integrator_steps = r.integer(steps, "mpcc.integrator_steps");
    if (M.integrator_steps < 1 || M.integrator_steps > kMaxIntegratorSteps) {
      r.fail(steps, "mpcc.integrator_steps",
             fmt::format("must be an integer in 1..{}, got {}", kMaxIntegratorSteps,
                         M.integrator_steps));
    }
  }
  YAML::Node w = r.child(mp, "weights", "mpcc.weights");
  r.only_keys(w, {"contour", "lag", "progress", "body_rate", "thrust_rate", "progress_accel"},
              "mpcc.weights");
  M.weights.contour =
      r.positive(r.child(w, "contour", "mpcc.weights.contour"), "mpcc.weights.contour");
  M.weights.lag = r.positive(r.child(w, "lag", "mpcc.weights.lag"), "mpcc.weights.lag");
  M.weights.progress =
      r.nonnegative(r.child(w, "progress", "mpcc.weights.progress"), "mpcc.weights.progress");
  M.weights.body_rate =
      r.vec3(r.child(w, "body_rate", "mpcc.weights.body_rate"), "mpcc.weights.body_rate");
  for (int i = 0; i < 3; ++i)
    if (M.weights.body_rate[i] < 0)
      r.fail(w["body_rate"], "mpcc.weights.body_rate", "every entry must be >= 0");
  M.weights.thrust_rate =
      r.positive(r.child(w, "thrust_rate", "mpcc.weights.thrust_rate"), "mpcc.weights.thrust_rate");
  M.weights.progress_accel = r.positive(r.child(w, "progress_accel", "mpcc.weights.progress_accel"),
                                        "mpcc.weights.progress_accel");

  // The collective-thrust range must hold at hover and be reachable by the rotors (else no
  // stage could satisfy the hard constraint): reported at the key's line.
  if (a.limits.has_collective_thrust) {
    double tmin = 0.0, tmax = 0.0;
    for (const auto& rot : P.rotors) {
      tmin += rot.thrust_min;
      tmax += rot.thrust_max;
    }
    tmin /= P.mass;
    tmax /= P.mass;
    const double lo = a.limits.collective_thrust_min, hi = a.limits.collective_thrust_max;
    if (!(lo <= P.gravity && P.gravity <= hi))
      r.fail(lim["collective_thrust"], "limits.collective_thrust",
             fmt::format("[{}, {}] m/s^2 does not contain the hover value gravity = {}", lo, hi,
                         P.gravity));
    if (lo > tmax || hi < tmin)
      r.fail(lim["collective_thrust"], "limits.collective_thrust",
             fmt::format("[{}, {}] m/s^2 is outside what the rotors produce, [{:.6g}, {:.6g}]", lo,
                         hi, tmin, tmax));
  }
  try {
    validate(a);
  } catch (const AirframeError& e) {
    throw AirframeError(fmt::format("{}: {}", origin, e.what()));
  }
  return a;
}

}  // namespace

Airframe parse_airframe(const std::string& yaml_text, const std::string& origin) {
  // Whatever yaml-cpp throws past the reader's own checks (a conversion, a bad subscript)
  // becomes an AirframeError with the file and line, never an exception of another type.
  try {
    return read_airframe(yaml_text, origin);
  } catch (const YAML::Exception& e) {
    throw AirframeError(fmt::format("{}:{}: {}", origin, e.mark.line + 1, e.msg));
  }
}

void validate(const Airframe& a) {
  const auto& P = a.params;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (P.inertia + P.inertia.transpose()));
  if ((P.inertia - P.inertia.transpose()).cwiseAbs().maxCoeff() >
      1e-12 * P.inertia.cwiseAbs().maxCoeff()) {
    throw AirframeError("key 'inertia': must be symmetric");
  }
  if (!(eig.eigenvalues().minCoeff() > 0)) {
    throw AirframeError(fmt::format("key 'inertia': not positive definite (smallest eigenvalue {})",
                                    eig.eigenvalues().minCoeff()));
  }
  double lift = 0;
  for (const auto& r : P.rotors) lift += r.thrust_max;
  if (lift <= P.mass * P.gravity) {
    throw AirframeError(fmt::format(
        "key 'rotors': cannot lift the vehicle (total thrust_max {:.3f} N <= weight {:.3f} N)",
        lift, P.mass * P.gravity));
  }
  // Allocation [collective thrust; torque] = G f must reach every direction around hover.
  Eigen::MatrixXd G(4, P.n_rotors());
  G.row(0).setOnes();
  G.bottomRows(3) = P.torque_map();
  Eigen::FullPivLU<Eigen::MatrixXd> lu(G);
  lu.setThreshold(1e-9);
  if (lu.rank() < 4) {
    const char* axes[] = {"roll", "pitch", "yaw"};
    // A torque axis the rotors cannot drive is a row that depends on the other rows.
    for (int k = 0; k < 3; ++k) {
      Eigen::MatrixXd others(3, P.n_rotors());
      int row = 0;
      for (int j = 0; j < 4; ++j)
        if (j != k + 1) others.row(row++) = G.row(j);
      Eigen::FullPivLU<Eigen::MatrixXd> lo(others);
      lo.setThreshold(1e-9);
      if (lo.rank() == lu.rank()) {
        throw AirframeError(fmt::format(
            "key 'rotors': the rotor set cannot produce {} torque independently of the others",
            axes[k]));
      }
    }
    throw AirframeError("key 'rotors': the thrust/torque map has rank < 4 (not fully actuated)");
  }
  if (a.mpcc.integrator_steps < 1 || a.mpcc.integrator_steps > kMaxIntegratorSteps) {
    throw AirframeError(fmt::format("key 'mpcc.integrator_steps': must be in 1..{}, got {}",
                                    kMaxIntegratorSteps, a.mpcc.integrator_steps));
  }
  if (a.mpcc.corridor_stages > a.mpcc.horizon) {
    throw AirframeError(fmt::format("key 'mpcc.corridor_stages': G = {} > N = {}",
                                    a.mpcc.corridor_stages, a.mpcc.horizon));
  }
}

Airframe load_airframe(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw AirframeError(fmt::format("{}: cannot open the airframe file", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_airframe(ss.str(), path);
}

}  // namespace loong::airframe
