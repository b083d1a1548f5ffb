#pragma once
// UDP (IPv4): one frame per datagram. Bound to a local address/port (port 0: the kernel picks
// one, see local_port()); sends to a fixed remote, or, with no remote configured, to whoever
// sent the last datagram (how a simulator or FCU-side peer answers an unknown client).
#include <memory>
#include <string>

#include "fcu/transport.hpp"

namespace loong::fcu {

struct UdpConfig {
  std::string local_host = "127.0.0.1";
  std::uint16_t local_port = 0;
  std::string remote_host;  // empty: reply to the last sender
  std::uint16_t remote_port = 0;
};

class UdpTransport : public Transport {
 public:
  static std::unique_ptr<UdpTransport> open(const UdpConfig& config, std::string* error);
  ~UdpTransport() override;

  IoResult write(std::span<const std::uint8_t> frame) override;  // kWouldBlock: no peer yet
  IoResult read(std::span<std::uint8_t> out) override;           // one datagram
  int fd() const override { return fd_; }
  std::uint16_t local_port() const { return local_port_; }

 private:
  explicit UdpTransport(int fd) : fd_(fd) {}
  int fd_;
  std::uint16_t local_port_ = 0;
  bool fixed_remote_ = false;
  bool have_peer_ = false;
  std::uint32_t peer_addr_ = 0;  // network byte order
  std::uint16_t peer_port_ = 0;  // network byte order
};

}  // namespace loong::fcu
