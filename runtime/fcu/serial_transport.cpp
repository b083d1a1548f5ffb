#include "fcu/serial_transport.hpp"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>

#include "fcu/socket_util.hpp"

namespace loong::fcu {

unsigned SerialTransport::speed_constant(int baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
#ifdef B460800
    case 460800:
      return B460800;
#endif
#ifdef B500000
    case 500000:
      return B500000;
#endif
#ifdef B921600
    case 921600:
      return B921600;
#endif
#ifdef B1000000
    case 1000000:
      return B1000000;
#endif
#ifdef B1500000
    case 1500000:
      return B1500000;
#endif
#ifdef B2000000
    case 2000000:
      return B2000000;
#endif
#ifdef B3000000
    case 3000000:
      return B3000000;
#endif
#ifdef B4000000
    case 4000000:
      return B4000000;
#endif
    default:
      return 0;
  }
}

std::unique_ptr<SerialTransport> SerialTransport::open(const std::string& path, int baud,
                                                       std::string* error) {
  const unsigned speed = speed_constant(baud);
  if (speed == 0) {
    if (error) *error = "serial " + path + ": unsupported baud rate " + std::to_string(baud);
    return nullptr;
  }
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    if (error) *error = detail::errno_text(("serial open " + path).c_str());
    return nullptr;
  }
  std::unique_ptr<SerialTransport> t(new SerialTransport(fd));
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) {
    if (error) *error = detail::errno_text(("serial " + path + " is not a terminal").c_str());
    return nullptr;
  }
  ::cfmakeraw(&tio);
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  tio.c_cflag |= CS8 | CLOCAL | CREAD;
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  if (::cfsetispeed(&tio, speed) != 0 || ::cfsetospeed(&tio, speed) != 0 ||
      ::tcsetattr(fd, TCSANOW, &tio) != 0) {
    if (error) *error = detail::errno_text(("serial configure " + path).c_str());
    return nullptr;
  }
  ::tcflush(fd, TCIOFLUSH);
  return t;
}

}  // namespace loong::fcu
