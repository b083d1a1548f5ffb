#include "fcu/fd_stream.hpp"

#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace loong::fcu {

FdStream::~FdStream() {
  if (fd_ >= 0) ::close(fd_);
}

IoResult FdStream::raw_write(const std::uint8_t* data, std::size_t n) {
  for (;;) {
    const ssize_t r = socket_ ? ::send(fd_, data, n, MSG_NOSIGNAL) : ::write(fd_, data, n);
    if (r >= 0) return {IoStatus::kOk, static_cast<std::size_t>(r), 0};
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return {IoStatus::kWouldBlock, 0, 0};
    if (errno == EPIPE || errno == ECONNRESET) return {IoStatus::kClosed, 0, errno};
    return {IoStatus::kError, 0, errno};
  }
}

IoResult FdStream::flush() {
  while (pending_len_ > 0) {
    const IoResult r = raw_write(pending_.data(), pending_len_);
    if (r.status != IoStatus::kOk) return r;
    std::memmove(pending_.data(), pending_.data() + r.bytes, pending_len_ - r.bytes);
    pending_len_ -= r.bytes;
    if (r.bytes == 0) return {IoStatus::kWouldBlock, 0, 0};
  }
  return {};
}

IoResult FdStream::write(std::span<const std::uint8_t> frame) {
  if (frame.size() > pending_.size()) return {IoStatus::kError, 0, EMSGSIZE};
  const IoResult f = flush();
  if (f.status == IoStatus::kClosed || f.status == IoStatus::kError) return f;
  std::size_t sent = 0;
  if (pending_len_ == 0) {
    const IoResult r = raw_write(frame.data(), frame.size());
    if (r.status == IoStatus::kClosed || r.status == IoStatus::kError) return r;
    sent = r.bytes;
  } else if (frame.size() > pending_.size() - pending_len_) {
    // Older bytes are still queued and this frame does not fit whole behind them.
    return {IoStatus::kWouldBlock, 0, 0};
  }
  // The unsent tail always fits: either the queue was empty (and a frame is at most its
  // capacity) or the check above passed.
  std::memcpy(pending_.data() + pending_len_, frame.data() + sent, frame.size() - sent);
  pending_len_ += frame.size() - sent;
  return {IoStatus::kOk, frame.size(), 0};
}

IoResult FdStream::read(std::span<std::uint8_t> out) {
  for (;;) {
    const ssize_t r = ::read(fd_, out.data(), out.size());
    if (r > 0) return {IoStatus::kOk, static_cast<std::size_t>(r), 0};
    // 0 is end of stream on a socket; a non-blocking tty never returns it for "no data".
    if (r == 0) return {socket_ ? IoStatus::kClosed : IoStatus::kWouldBlock, 0, 0};
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return {IoStatus::kWouldBlock, 0, 0};
    // EIO: the other side of a pseudo-terminal (or a USB serial adapter) went away.
    if (errno == ECONNRESET || errno == EIO) return {IoStatus::kClosed, 0, errno};
    return {IoStatus::kError, 0, errno};
  }
}

}  // namespace loong::fcu
