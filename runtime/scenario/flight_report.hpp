// Results of a campaign for people and scripts: the JSON record (issue 5's keys `trials`,
// `successes`, `avg_speed`, `avg_peak_speed`, `avg_flight_time`, `compute_ms_mean`,
// `compute_ms_p99`, `min_clearance`, plus limits used, corridor violations, real-time ratio and
// one record per trial) and the report folder: top view of the world with the flown paths
// coloured by speed, speed and normalised thrust over time (the paper's Fig. 1b / 7b), and a
// Markdown summary. Both are written so that a reader never sees a half-written result: the JSON
// through a temporary file renamed into place, the folder built under a temporary name and
// renamed at the end.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "scenario/level_flight_bound.hpp"
#include "scenario/point_mass_bound.hpp"
#include "scenario/scenario_runner.hpp"
#include "sim/world.hpp"

namespace loong::scenario {

struct ReportContext {
  std::string world_spec, world_description, airframe, controller;
  Eigen::Vector3d start = Eigen::Vector3d::Zero(), goal = Eigen::Vector3d::Zero();
  std::uint64_t seed = 1;
  double robot_radius = 0.2;
  double mass = 1.0;              // kg
  double collective_limit = 0.0;  // m/s^2, sum(thrust_max) / mass
  Eigen::Vector3d body_rate_limit = Eigen::Vector3d::Zero();
  std::optional<PointMassBound> bound;  // straight start -> goal, if computed
  // The thrust-vector point mass with the body's anisotropic drag (tighter), if computed.
  std::optional<LevelFlightBound> body_drag_bound;
  // Speed over time of `bound` (overlaid on speed.svg), if computed.
  std::optional<LevelFlightBound> bound_profile;
  FailureConfig failure;  // the runner's cause rule (its ground height is drawn in side views)
};

nlohmann::json campaign_json(const CampaignResult& result, const ReportContext& context);

// Writes top_view.svg, speed.svg, thrust.svg, summary.md and, per failed trial i,
// failure_<i>_{top,side,profile}.svg (failure_report.hpp) into `dir` (replacing an existing
// folder of that name only once everything is written). Throws std::runtime_error naming the
// path on I/O failure; a failed write leaves `dir` as it was.
void write_report_folder(const std::string& dir, const CampaignResult& result,
                         const ReportContext& context, const sim::World& world);

// Markdown summary (also printed by the CLI).
std::string summary_markdown(const CampaignResult& result, const ReportContext& context);

}  // namespace loong::scenario
