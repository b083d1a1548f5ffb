// Per-cycle compute breakdown of a campaign as CSV (`loong sim --profile FILE`): one row per
// control cycle with its thread CPU time, whether a LiDAR frame arrived, the phases of
// frontend/cycle_profile.hpp (ms; "other" = the rest of the step), the work counters, and the
// flight beside them: position, tilt, collective, clearance, corridor excess, fallback, the path
// left to the braking end (999 for none) and whether the braking holds.
#pragma once

#include <string>

#include "scenario/scenario_runner.hpp"

namespace loong::scenario {

std::string cycle_profile_csv(const CampaignResult& campaign);

}  // namespace loong::scenario
