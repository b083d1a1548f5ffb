#include "validation/check_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace loong::validation {
namespace {

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

std::pair<std::string, std::string> split_key(const std::string& key) {
  const auto dot = key.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == key.size()) {
    throw std::invalid_argument("check key '" + key + "' must read group.name");
  }
  return {key.substr(0, dot), key.substr(dot + 1)};
}

}  // namespace

Check& Report::add(const std::string& key, double value, double tolerance, bool gated,
                   std::string detail) {
  split_key(key);
  Check c;
  c.key = key;
  c.value = value;
  c.tolerance = tolerance;
  c.gated = gated;
  // A report-only check passes whenever it was measured.
  c.pass = !std::isnan(value) && (!gated || value <= tolerance);
  c.detail = std::move(detail);
  checks_.push_back(std::move(c));
  return checks_.back();
}

Check& Report::add_failure(const std::string& key, double tolerance, bool gated,
                           std::string reason) {
  Check& c = add(key, std::nan(""), tolerance, gated, std::move(reason));
  c.pass = false;
  return c;
}

const Check* Report::find(const std::string& key) const {
  for (const Check& c : checks_) {
    if (c.key == key) return &c;
  }
  return nullptr;
}

bool Report::pass() const {
  bool any = false;
  for (const Check& c : checks_) {
    if (!c.gated) continue;
    any = true;
    if (!c.pass) return false;
  }
  return any;
}

nlohmann::json Report::to_json() const {
  nlohmann::json j;
  j["pass"] = pass();
  j["checks"] = nlohmann::json::array();
  for (const Check& c : checks_) {
    const auto [group, name] = split_key(c.key);
    j[group][name] = number_or_null(c.value);
    j[group][name + "_tolerance"] = c.gated ? number_or_null(c.tolerance) : nullptr;
    j[group][name + "_pass"] = c.pass;
    nlohmann::json e = {{"key", c.key},
                        {"value", number_or_null(c.value)},
                        {"tolerance", c.gated ? number_or_null(c.tolerance) : nullptr},
                        {"gated", c.gated},
                        {"pass", c.pass},
                        {"detail", c.detail}};
    if (!c.extra.is_null()) e["extra"] = c.extra;
    j["checks"].push_back(std::move(e));
  }
  return j;
}

std::string Report::markdown_table() const {
  std::string s = "| check | value | tolerance | gated | result | detail |\n";
  s += "|---|---|---|---|---|---|\n";
  for (const Check& c : checks_) {
    const std::string value = std::isnan(c.value) ? "n/a" : fmt::format("{:.3e}", c.value);
    std::string detail = c.detail;
    std::replace(detail.begin(), detail.end(), '\n', ' ');
    std::replace(detail.begin(), detail.end(), '|', '/');
    const std::string tol = c.gated ? fmt::format("{:.1e}", c.tolerance) : "-";
    s += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", c.key, value, tol,
                     c.gated ? "yes" : "no (reported)", c.pass ? "pass" : "**FAIL**", detail);
  }
  return s;
}

}  // namespace loong::validation
