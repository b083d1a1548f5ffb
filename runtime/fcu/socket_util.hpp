#pragma once
// IPv4 address resolution shared by the socket transports.
#include <netinet/in.h>

#include <cstdint>
#include <string>

namespace loong::fcu::detail {

// Resolves host (dotted quad or a name such as "localhost") and port into `out`.
bool resolve_ipv4(const std::string& host, std::uint16_t port, sockaddr_in& out,
                  std::string* error);
std::string errno_text(const char* what);

}  // namespace loong::fcu::detail
