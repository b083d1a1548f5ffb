#include "fcu/udp_transport.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>

#include "fcu/socket_util.hpp"

namespace loong::fcu {

std::unique_ptr<UdpTransport> UdpTransport::open(const UdpConfig& config, std::string* error) {
  sockaddr_in local{};
  if (!detail::resolve_ipv4(config.local_host, config.local_port, local, error)) return nullptr;
  sockaddr_in remote{};
  const bool fixed = !config.remote_host.empty();
  if (fixed && !detail::resolve_ipv4(config.remote_host, config.remote_port, remote, error)) {
    return nullptr;
  }
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    if (error) *error = detail::errno_text("udp socket");
    return nullptr;
  }
  std::unique_ptr<UdpTransport> t(new UdpTransport(fd));
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    if (error) *error = detail::errno_text("udp bind");
    return nullptr;
  }
  sockaddr_in bound{};
  socklen_t len = sizeof bound;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &len);
  t->local_port_ = ntohs(bound.sin_port);
  if (fixed) {
    t->fixed_remote_ = true;
    t->have_peer_ = true;
    t->peer_addr_ = remote.sin_addr.s_addr;
    t->peer_port_ = remote.sin_port;
  }
  return t;
}

UdpTransport::~UdpTransport() {
  if (fd_ >= 0) ::close(fd_);
}

IoResult UdpTransport::write(std::span<const std::uint8_t> frame) {
  if (!have_peer_) return {IoStatus::kWouldBlock, 0, 0};
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = peer_addr_;
  to.sin_port = peer_port_;
  for (;;) {
    const ssize_t r = ::sendto(fd_, frame.data(), frame.size(), 0,
                               reinterpret_cast<const sockaddr*>(&to), sizeof to);
    if (r >= 0) return {IoStatus::kOk, static_cast<std::size_t>(r), 0};
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return {IoStatus::kWouldBlock, 0, 0};
    // ICMP port unreachable from an earlier datagram: the peer is not (yet) listening. UDP
    // has no connection to lose; report it as a dropped frame.
    if (errno == ECONNREFUSED) return {IoStatus::kWouldBlock, 0, errno};
    return {IoStatus::kError, 0, errno};
  }
}

IoResult UdpTransport::read(std::span<std::uint8_t> out) {
  for (;;) {
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const ssize_t r =
        ::recvfrom(fd_, out.data(), out.size(), 0, reinterpret_cast<sockaddr*>(&from), &len);
    if (r >= 0) {
      if (!fixed_remote_) {
        have_peer_ = true;
        peer_addr_ = from.sin_addr.s_addr;
        peer_port_ = from.sin_port;
      }
      return {IoStatus::kOk, static_cast<std::size_t>(r), 0};
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ECONNREFUSED) {
      return {IoStatus::kWouldBlock, 0, 0};
    }
    return {IoStatus::kError, 0, errno};
  }
}

}  // namespace loong::fcu
