#include "cli_io.hpp"

#include <fmt/core.h>

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace loong::cli {
namespace {

constexpr double kMaxCoordinate = 1e9;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// The text is echoed in errors: control bytes escaped (a NUL would cut the message short) and
// shortened past what a user could read anyway.
std::string shown(std::string_view text) {
  std::string out;
  std::size_t i = 0;
  for (; i < text.size() && out.size() < 80; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    out += c < 0x20 || c == 0x7f ? fmt::format("\\x{:02x}", c) : std::string(1, text[i]);
  }
  return i < text.size() ? out + "..." : out;
}

}  // namespace

Eigen::Vector3d parse_point(std::string_view text, const char* name) {
  const auto bad = [&](const std::string& why) {
    return std::runtime_error(fmt::format("{} must be X,Y,Z (three finite numbers), got '{}': {}",
                                          name, shown(text), why));
  };
  Eigen::Vector3d p;
  std::size_t pos = 0;
  for (int k = 0; k < 3; ++k) {
    const std::size_t comma = k < 2 ? text.find(',', pos) : text.size();
    if (comma == std::string_view::npos)
      throw bad(fmt::format("{} comma{} missing", 2 - k, k == 1 ? "" : "s"));
    const std::string_view item = trim(text.substr(pos, comma - pos));
    const char* const axis = k == 0 ? "X" : k == 1 ? "Y" : "Z";
    if (item.empty()) throw bad(fmt::format("{} is empty", axis));
    // from_chars takes no leading '+'; accept it as the shell user means it.
    const std::string_view digits = item.front() == '+' ? item.substr(1) : item;
    double v = 0.0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (ec == std::errc::result_out_of_range)
      throw bad(fmt::format("{} '{}' is out of range", axis, shown(item)));
    if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty() ||
        digits.front() == '+' || !std::isfinite(v))
      throw bad(fmt::format("{} '{}' is not a finite number", axis, shown(item)));
    if (std::fabs(v) > kMaxCoordinate)
      throw bad(fmt::format("{} = {} exceeds {:g} m", axis, v, kMaxCoordinate));
    p[k] = v;
    pos = comma + 1;
  }
  return p;
}

std::vector<Eigen::Vector3d> parse_point_list(std::string_view text, const char* name) {
  std::vector<Eigen::Vector3d> out;
  if (text.empty()) return out;
  std::size_t pos = 0;
  for (std::size_t index = 0;; ++index) {
    const std::size_t end = std::min(text.find(';', pos), text.size());
    if (index >= kMaxPointListSize)
      throw std::runtime_error(fmt::format("{}: more than {} points", name, kMaxPointListSize));
    const std::string_view item = text.substr(pos, end - pos);
    if (trim(item).empty())
      throw std::runtime_error(fmt::format(
          "{}: point {} is empty (points are X,Y,Z separated by ';', no ';' at either end)", name,
          index));
    out.push_back(parse_point(item, fmt::format("{} point {}", name, index).c_str()));
    if (end == text.size()) break;
    pos = end + 1;
  }
  return out;
}

nlohmann::json polytope_json(const corridor::Polytope& p) {
  nlohmann::json A = nlohmann::json::array(), b = nlohmann::json::array();
  for (const corridor::Halfspace& h : p.faces) {
    A.push_back({h.a.x(), h.a.y(), h.a.z()});
    b.push_back(h.b);
  }
  return {{"A", A}, {"b", b}};
}

}  // namespace loong::cli
