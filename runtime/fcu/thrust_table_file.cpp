#include "fcu/thrust_table_file.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

namespace loong::fcu {
namespace {

// Parses one number token completely (from_chars: no locale, no partial "1.5abc").
bool number(const std::string& token, double& out) {
  const char* end = token.data() + token.size();
  const auto r = std::from_chars(token.data(), end, out);
  return r.ec == std::errc() && r.ptr == end;
}

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

std::optional<ThrustCurve> parse_thrust_table(const std::string& text, const std::string& name,
                                              std::string* error) {
  std::vector<std::pair<double, double>> points;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  const auto fail = [&](const std::string& why) -> std::optional<ThrustCurve> {
    if (error) *error = name + ":" + std::to_string(line_no) + ": " + why;
    return std::nullopt;
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    for (char& c : line) {
      if (c == ',' || c == '\t' || c == '\r') c = ' ';
    }
    std::istringstream fields(line);
    std::vector<std::string> tokens;
    for (std::string t; fields >> t;) tokens.push_back(t);
    if (tokens.empty()) continue;
    if (tokens.size() != 2) {
      return fail("expected 2 values (throttle, thrust), got " + std::to_string(tokens.size()));
    }
    double u = 0, thrust = 0;
    if (!number(tokens[0], u)) return fail("throttle '" + tokens[0] + "' is not a number");
    if (!number(tokens[1], thrust)) return fail("thrust '" + tokens[1] + "' is not a number");
    if (!std::isfinite(u) || !std::isfinite(thrust)) return fail("values must be finite");
    if (u < 0 || u > 1) return fail("throttle must be in [0, 1], got " + fmt(u));
    if (thrust < 0) return fail("thrust must be >= 0, got " + fmt(thrust));
    if (points.empty() && u != 0) return fail("the first point must be throttle 0");
    if (!points.empty()) {
      if (u <= points.back().first) {
        return fail("throttle must increase (got " + fmt(u) + " after " + fmt(points.back().first) +
                    ")");
      }
      if (thrust <= points.back().second) {
        return fail("thrust must increase (got " + fmt(thrust) + " after " +
                    fmt(points.back().second) + ")");
      }
    }
    points.emplace_back(u, thrust);
  }
  if (points.size() < 2) return fail("need at least 2 points");
  if (points.back().first != 1.0) return fail("the last point must be throttle 1");
  auto curve = ThrustCurve::table(std::move(points));
  if (!curve) return fail("not a valid thrust table");
  return curve;
}

std::optional<ThrustCurve> load_thrust_table(const std::string& path, std::string* error) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    if (error) *error = path + ": cannot open";
    return std::nullopt;
  }
  std::ostringstream text;
  text << f.rdbuf();
  return parse_thrust_table(text.str(), path, error);
}

}  // namespace loong::fcu
