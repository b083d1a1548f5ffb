#include "fcu/transport.hpp"

#include <poll.h>

#include <cerrno>

namespace loong::fcu {

bool Transport::wait_readable(int timeout_ms) const {
  pollfd p{fd(), POLLIN, 0};
  for (;;) {
    const int r = ::poll(&p, 1, timeout_ms);
    if (r < 0 && errno == EINTR) continue;
    return r > 0;
  }
}

}  // namespace loong::fcu
