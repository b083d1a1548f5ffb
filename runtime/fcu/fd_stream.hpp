#pragma once
// A non-blocking stream file descriptor (TCP socket or serial line) with the fixed pending
// buffer described in transport.hpp. Owns the descriptor.
#include <array>

#include "fcu/transport.hpp"

namespace loong::fcu {

class FdStream : public Transport {
 public:
  static constexpr std::size_t kPendingCapacity = 4096;

  IoResult write(std::span<const std::uint8_t> frame) override;
  IoResult read(std::span<std::uint8_t> out) override;
  IoResult flush() override;
  int fd() const override { return fd_; }
  std::size_t pending() const { return pending_len_; }
  ~FdStream() override;

 protected:
  FdStream(int fd, bool socket) : fd_(fd), socket_(socket) {}

 private:
  IoResult raw_write(const std::uint8_t* data, std::size_t n);

  int fd_;
  bool socket_;  // send(MSG_NOSIGNAL): a closed peer is kClosed, not SIGPIPE
  std::array<std::uint8_t, kPendingCapacity> pending_{};
  std::size_t pending_len_ = 0;
};

}  // namespace loong::fcu
