// Pictures and records of a failed trial (failure_analysis.hpp gives its cause):
//   failure_<i>_top.svg      x-y, +-15 m around the failure point: world obstacles (grey) and
//                            sensed points (orange) of a height slice, the corridors of the last
//                            cycles sliced at the vehicle's height (blue), the MPCC plans of the
//                            last cycles (thin magenta), the flown path coloured by speed, the
//                            failure point (red ring);
//   failure_<i>_side.svg     the same along the track (horizontal direction of the last second of
//                            flight) against z, in a 2 m slab around the vertical plane through
//                            the failure point (vertical scale exaggerated), with the ground line;
//   failure_<i>_profile.svg  speed, collective thrust (with its limit) and tilt over time.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "scenario/flight_report.hpp"

namespace loong::scenario {

// The per-trial "failure" record: null for a success.
nlohmann::json failure_json(const TrialResult& trial);

// One Markdown table row: trial, cause, time, position, speed, tilt, statuses, corridor cycles.
std::string failure_summary_row(int index, const TrialResult& trial);

// Writes the three pictures of a failed trial into `dir` (nothing for a success).
void write_failure_pictures(const std::string& dir, int index, const TrialResult& trial,
                            const ReportContext& context, const sim::World& world);

}  // namespace loong::scenario
