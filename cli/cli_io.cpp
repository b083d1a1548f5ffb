#include "cli_io.hpp"

#include <fmt/core.h>

#include <sstream>
#include <stdexcept>

namespace loong::cli {

Eigen::Vector3d parse_point(const std::string& text, const char* name) {
  std::stringstream ss(text);
  Eigen::Vector3d p;
  char c1 = 0, c2 = 0;
  if (!(ss >> p.x() >> c1 >> p.y() >> c2 >> p.z()) || c1 != ',' || c2 != ',' || !p.allFinite() ||
      !(ss >> std::ws).eof())
    throw std::runtime_error(
        fmt::format("{} must be X,Y,Z (three finite numbers), got '{}'", name, text));
  return p;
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
