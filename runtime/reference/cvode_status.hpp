#pragma once
// CVODE return-flag names as text, for result structs and error messages.

#include <string>

namespace loong::reference {

// CVodeGetReturnFlagName(flag) as a std::string (CVODE returns a malloc'd buffer we free here).
std::string cvodeFlagName(int flag);

}  // namespace loong::reference
