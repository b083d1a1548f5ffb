#pragma once
// TCP (IPv4) streams: a client connection (Betaflight's SITL serves MSP on port 5761; PX4's
// SITL MAVLink on TCP too), and a listener that accepts one client at a time, for the side
// that plays the FCU in software-in-the-loop runs and tests. Nagle is off: frames are small
// and latency matters more than packet count.
#include <memory>
#include <string>

#include "fcu/fd_stream.hpp"

namespace loong::fcu {

class TcpTransport : public FdStream {
 public:
  // Connects within timeout_ms (the only blocking call of the module: a poll on the
  // non-blocking connect). nullptr and `error` on failure.
  static std::unique_ptr<TcpTransport> connect(const std::string& host, std::uint16_t port,
                                               int timeout_ms, std::string* error);

 private:
  friend class TcpListener;
  explicit TcpTransport(int fd) : FdStream(fd, true) {}
};

class TcpListener {
 public:
  // port 0: the kernel picks one (see port()).
  static std::unique_ptr<TcpListener> listen(const std::string& host, std::uint16_t port,
                                             std::string* error);
  ~TcpListener();
  TcpListener(const TcpListener&) = delete;
  TcpListener& operator=(const TcpListener&) = delete;

  // A connected client, or nullptr if none is waiting (non-blocking).
  std::unique_ptr<TcpTransport> accept();
  bool wait_acceptable(int timeout_ms) const;
  std::uint16_t port() const { return port_; }
  int fd() const { return fd_; }

 private:
  explicit TcpListener(int fd) : fd_(fd) {}
  int fd_;
  std::uint16_t port_ = 0;
};

}  // namespace loong::fcu
