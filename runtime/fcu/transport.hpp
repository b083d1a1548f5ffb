#pragma once
// The byte pipes under an FCU link: UDP, TCP (client and a one-client listener for the
// software-in-the-loop side) and serial (termios). All are non-blocking: read() returns what
// is there or kWouldBlock, write() never waits. poll() on fd() is how a loop sleeps.
//
// Frames are never split on purpose: a datagram transport sends one frame per write(); a
// stream transport queues what the kernel did not take in a fixed buffer and sends it first
// on the next write()/flush(), and refuses (kWouldBlock) a frame that does not fit whole, so
// a slow line drops whole frames rather than corrupting them.
#include <cstddef>
#include <cstdint>
#include <span>

namespace loong::fcu {

enum class IoStatus : std::uint8_t { kOk, kWouldBlock, kClosed, kError };

struct IoResult {
  IoStatus status = IoStatus::kOk;
  std::size_t bytes = 0;
  int error = 0;  // errno for kError
};

class Transport {
 public:
  virtual ~Transport() = default;
  Transport() = default;
  Transport(const Transport&) = delete;
  Transport& operator=(const Transport&) = delete;

  virtual IoResult write(std::span<const std::uint8_t> frame) = 0;
  virtual IoResult read(std::span<std::uint8_t> out) = 0;
  // Sends queued bytes (stream transports); kOk when nothing is left.
  virtual IoResult flush() { return {}; }
  virtual int fd() const = 0;

  // poll() for readability: true if read() would not block, false on timeout.
  bool wait_readable(int timeout_ms) const;
};

}  // namespace loong::fcu
