#include "fcu/tcp_transport.hpp"

#include <arpa/inet.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "fcu/socket_util.hpp"

namespace loong::fcu {
namespace {

void no_delay(int fd) {
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
}

}  // namespace

std::unique_ptr<TcpTransport> TcpTransport::connect(const std::string& host, std::uint16_t port,
                                                    int timeout_ms, std::string* error) {
  sockaddr_in to{};
  if (!detail::resolve_ipv4(host, port, to, error)) return nullptr;
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    if (error) *error = detail::errno_text("tcp socket");
    return nullptr;
  }
  std::unique_ptr<TcpTransport> t(new TcpTransport(fd));
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&to), sizeof to) != 0) {
    if (errno != EINPROGRESS) {
      if (error) *error = detail::errno_text(("tcp connect " + host).c_str());
      return nullptr;
    }
    pollfd p{fd, POLLOUT, 0};
    int r;
    do {
      r = ::poll(&p, 1, timeout_ms);
    } while (r < 0 && errno == EINTR);
    if (r == 0) {
      if (error) *error = "tcp connect " + host + ": timed out";
      return nullptr;
    }
    int so_error = 0;
    socklen_t len = sizeof so_error;
    ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &so_error, &len);
    if (r < 0 || so_error != 0) {
      if (error) *error = "tcp connect " + host + ": " + std::strerror(r < 0 ? errno : so_error);
      return nullptr;
    }
  }
  no_delay(fd);
  return t;
}

std::unique_ptr<TcpListener> TcpListener::listen(const std::string& host, std::uint16_t port,
                                                 std::string* error) {
  sockaddr_in local{};
  if (!detail::resolve_ipv4(host, port, local, error)) return nullptr;
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    if (error) *error = detail::errno_text("tcp socket");
    return nullptr;
  }
  std::unique_ptr<TcpListener> l(new TcpListener(fd));
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0 ||
      ::listen(fd, 1) != 0) {
    if (error) *error = detail::errno_text("tcp listen");
    return nullptr;
  }
  sockaddr_in bound{};
  socklen_t len = sizeof bound;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &len);
  l->port_ = ntohs(bound.sin_port);
  return l;
}

TcpListener::~TcpListener() {
  if (fd_ >= 0) ::close(fd_);
}

std::unique_ptr<TcpTransport> TcpListener::accept() {
  for (;;) {
    const int fd = ::accept4(fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd >= 0) {
      no_delay(fd);
      return std::unique_ptr<TcpTransport>(new TcpTransport(fd));
    }
    if (errno == EINTR) continue;
    return nullptr;
  }
}

bool TcpListener::wait_acceptable(int timeout_ms) const {
  pollfd p{fd_, POLLIN, 0};
  for (;;) {
    const int r = ::poll(&p, 1, timeout_ms);
    if (r < 0 && errno == EINTR) continue;
    return r > 0;
  }
}

}  // namespace loong::fcu
