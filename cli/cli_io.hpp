#pragma once
// Argument parsing and JSON output shared by the subcommands.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

#include "corridor/polytope.hpp"

namespace loong::cli {

// "X,Y,Z" -> point; throws std::runtime_error naming the option on anything else.
Eigen::Vector3d parse_point(const std::string& text, const char* name);

// A polytope as {"A": [[ax, ay, az], ...], "b": [...]} with A p <= b inside.
nlohmann::json polytope_json(const corridor::Polytope& p);

}  // namespace loong::cli
