#pragma once
// Translation between Ipopt's ApplicationReturnStatus and loong's IpoptStatus.

#include <coin/IpReturnCodes.hpp>

#include "reference/ipopt_nlp.hpp"

namespace loong::reference {

IpoptStatus fromIpoptStatus(Ipopt::ApplicationReturnStatus status);

}  // namespace loong::reference
