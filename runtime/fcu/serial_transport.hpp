#pragma once
// A serial line (termios): raw 8N1, no flow control, non-blocking, at a standard baud rate
// (9600 .. 4000000 where the platform defines it). Works on USB-serial adapters and on
// pseudo-terminals (the tests use one).
#include <memory>
#include <string>

#include "fcu/fd_stream.hpp"

namespace loong::fcu {

class SerialTransport : public FdStream {
 public:
  // nullptr and `error` for an unknown baud rate, a path that cannot be opened, or a device
  // that is not a terminal.
  static std::unique_ptr<SerialTransport> open(const std::string& path, int baud,
                                               std::string* error);
  // The termios speed constant for a baud rate, or 0 if there is none.
  static unsigned speed_constant(int baud);

 private:
  explicit SerialTransport(int fd) : FdStream(fd, false) {}
};

}  // namespace loong::fcu
