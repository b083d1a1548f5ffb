#pragma once
// Reads a measured thrust calibration (a test-stand sweep) into a ThrustCurve table.
//
// Text, one point per line: throttle fraction u in [0, 1] and collective thrust in newtons,
// separated by whitespace or one comma; '#' starts a comment; blank lines are skipped. The
// first point must be u = 0 and the last u = 1, both columns strictly increasing, every value
// finite. Any violation is an error naming the file, the line and the reason, e.g.
//   calib.txt:4: thrust must increase (got 7.9 after 8.1)
#include <optional>
#include <string>

#include "fcu/thrust_curve.hpp"

namespace loong::fcu {

std::optional<ThrustCurve> parse_thrust_table(const std::string& text, const std::string& name,
                                              std::string* error);
std::optional<ThrustCurve> load_thrust_table(const std::string& path, std::string* error);

}  // namespace loong::fcu
