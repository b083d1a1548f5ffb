#pragma once
// Every field of a front-end reference configuration as JSON: `loong sim` and `loong plan` write
// it into their --json output ("frontend_config"), so a result names the planner settings that
// made it, and the two commands can be compared field by field.
#include <nlohmann/json.hpp>

#include "scenario/frontend_reference.hpp"

namespace loong::config {

nlohmann::json frontend_config_json(const scenario::FrontEndReferenceConfig& config);

}  // namespace loong::config
