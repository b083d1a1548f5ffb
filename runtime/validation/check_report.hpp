#pragma once
// The result of `loong validate`: a list of named checks, each a measured value beside the
// tolerance it was held to. Gated checks decide `pass`; report-only checks (e.g. the Euler
// discretisation error the paper's model accepts) are shown but never fail the run. A check whose
// measurement could not be made (CVODE or Ipopt failed) carries the tool's own status text and
// fails when gated.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace loong::validation {

struct Check {
  std::string key;         // "integrator.rk4_step_max_err": group before the first dot
  double value = 0.0;      // the measured value (NaN when it could not be measured)
  double tolerance = 0.0;  // gated: pass when value <= tolerance; report-only: unused
  bool gated = true;
  bool pass = false;
  std::string detail;    // what was measured, or why it failed
  nlohmann::json extra;  // per-block / per-case breakdown
};

class Report {
 public:
  // A measured value; pass = value <= tolerance for gated checks, value measured (not NaN) for
  // report-only ones, whose tolerance is not written.
  Check& add(const std::string& key, double value, double tolerance, bool gated,
             std::string detail = {});
  // A measurement that could not be made: value NaN, fails when gated, reason = the tool's text.
  Check& add_failure(const std::string& key, double tolerance, bool gated, std::string reason);

  const std::vector<Check>& checks() const { return checks_; }
  const Check* find(const std::string& key) const;
  bool pass() const;  // every gated check passed (false when there is none)

  // {"pass": bool, "<group>": {"<name>": value, "<name>_tolerance": tol, ...}, "checks": [...]}.
  // NaN values are written as null.
  nlohmann::json to_json() const;
  // Markdown table of every check.
  std::string markdown_table() const;

 private:
  std::vector<Check> checks_;
};

}  // namespace loong::validation
