#include "reference/cvode_status.hpp"

#include <cvode/cvode.h>

#include <cstdlib>

namespace loong::reference {

std::string cvodeFlagName(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  if (name == nullptr) return "CVODE flag " + std::to_string(flag);
  std::string text(name);
  std::free(name);
  return text;
}

}  // namespace loong::reference
