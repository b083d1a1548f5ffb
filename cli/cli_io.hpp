#pragma once
// Argument parsing and JSON output shared by the subcommands.
#include <Eigen/Core>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "corridor/polytope.hpp"

namespace loong::cli {

// Most points a point list (`--waypoints`) may hold.
inline constexpr std::size_t kMaxPointListSize = 10000;

// "X,Y,Z" -> point: three decimal numbers, finite and of magnitude <= 1e9 m, separated by
// commas (blanks around each number allowed, nothing else). Throws std::runtime_error naming the
// option and the reason on anything else.
Eigen::Vector3d parse_point(std::string_view text, const char* name);

// "X,Y,Z;X,Y,Z;..." -> points (empty text: none); an empty item (";;", a leading or trailing
// ';') is an error, as are more than kMaxPointListSize points. Errors name the item's index.
std::vector<Eigen::Vector3d> parse_point_list(std::string_view text, const char* name);

// A polytope as {"A": [[ax, ay, az], ...], "b": [...]} with A p <= b inside.
nlohmann::json polytope_json(const corridor::Polytope& p);

}  // namespace loong::cli
