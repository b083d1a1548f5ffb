// Transports over real loopback sockets and a pseudo-terminal. Every wait is a poll with a
// generous bound that only guards against a hang; assertions are on the bytes that arrive.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cstdlib>

#include "fcu/msp_frame.hpp"
#include "fcu/serial_transport.hpp"
#include "fcu/tcp_transport.hpp"
#include "fcu/udp_transport.hpp"
#include "fcu_test_util.hpp"

namespace loong::fcu {
namespace {

using test::Bytes;
using test::bytes;

constexpr int kHangGuardMs = 5000;

Bytes read_some(Transport& t) {
  Bytes buf(2048);
  if (!t.wait_readable(kHangGuardMs)) return {};
  const IoResult r = t.read(buf);
  if (r.status != IoStatus::kOk) return {};
  buf.resize(r.bytes);
  return buf;
}

TEST(Transport, UdpExchangeAndReplyToLastSender) {
  std::string err;
  auto server = UdpTransport::open({"127.0.0.1", 0, "", 0}, &err);
  ASSERT_TRUE(server) << err;
  auto client = UdpTransport::open({"127.0.0.1", 0, "127.0.0.1", server->local_port()}, &err);
  ASSERT_TRUE(client) << err;
  Bytes nothing(16);
  EXPECT_EQ(server->read(nothing).status, IoStatus::kWouldBlock);
  EXPECT_EQ(server->write(bytes({1})).status, IoStatus::kWouldBlock);  // no peer known yet

  const Bytes frame = bytes({'$', 'M', '<', 0, 1, 1});
  ASSERT_EQ(client->write(frame).status, IoStatus::kOk);
  EXPECT_EQ(read_some(*server), frame);
  const Bytes reply = bytes({'$', 'M', '>', 3, 1, 0, 1, 45, 46});
  ASSERT_EQ(server->write(reply).status, IoStatus::kOk);
  EXPECT_EQ(read_some(*client), reply);
}

TEST(Transport, UdpRejectsBadAddress) {
  std::string err;
  EXPECT_FALSE(UdpTransport::open({"not a host name", 0, "", 0}, &err));
  EXPECT_FALSE(err.empty());
}

TEST(Transport, TcpStreamCarriesManyFramesIntactBothWays) {
  std::string err;
  auto listener = TcpListener::listen("127.0.0.1", 0, &err);
  ASSERT_TRUE(listener) << err;
  auto client = TcpTransport::connect("127.0.0.1", listener->port(), kHangGuardMs, &err);
  ASSERT_TRUE(client) << err;
  ASSERT_TRUE(listener->wait_acceptable(kHangGuardMs));
  auto server = listener->accept();
  ASSERT_TRUE(server);
  EXPECT_FALSE(listener->accept());  // nobody else waiting

  constexpr int kFrames = 300;
  Bytes frame(64);
  for (int i = 0; i < kFrames; ++i) {
    const Bytes payload = bytes({i & 0xFF, i >> 8, 7, 7});
    frame.resize(kMspMaxFrameSize);
    frame.resize(encode_msp_frame(MspVersion::kV2, MspDirection::kRequest, 200, payload, frame));
    ASSERT_EQ(client->write(frame).status, IoStatus::kOk);
  }
  while (client->pending() > 0) ASSERT_NE(client->flush().status, IoStatus::kError);
  MspParser parser;
  int received = 0;
  int in_order = 0;
  Bytes buf(4096);
  while (received < kFrames && server->wait_readable(kHangGuardMs)) {
    const IoResult r = server->read(buf);
    ASSERT_EQ(r.status, IoStatus::kOk);
    parser.feed(std::span(buf).first(r.bytes), [&](const MspFrameView& f) {
      if (f.payload.size() == 4 && (f.payload[0] | f.payload[1] << 8) == received) ++in_order;
      ++received;
    });
  }
  EXPECT_EQ(received, kFrames);
  EXPECT_EQ(in_order, kFrames);
  EXPECT_EQ(parser.counters().checksum_errors, 0u);

  const Bytes reply = bytes({'$', 'M', '>', 0, 200, 200});
  ASSERT_EQ(server->write(reply).status, IoStatus::kOk);
  EXPECT_EQ(read_some(*client), reply);

  client.reset();  // close: the server sees the end of the stream
  ASSERT_TRUE(server->wait_readable(kHangGuardMs));
  EXPECT_EQ(server->read(buf).status, IoStatus::kClosed);
  // Writing into a closed connection is reported, never a SIGPIPE.
  IoResult w;
  for (int i = 0; i < 50; ++i) {
    w = server->write(reply);
    if (w.status == IoStatus::kClosed || w.status == IoStatus::kError) break;
    usleep(1000);
  }
  EXPECT_TRUE(w.status == IoStatus::kClosed || w.status == IoStatus::kError);
}

TEST(Transport, TcpConnectToAClosedPortFails) {
  std::string err;
  std::uint16_t port = 0;
  {
    auto l = TcpListener::listen("127.0.0.1", 0, &err);
    ASSERT_TRUE(l) << err;
    port = l->port();
  }
  EXPECT_FALSE(TcpTransport::connect("127.0.0.1", port, kHangGuardMs, &err));
  EXPECT_NE(err.find("refused"), std::string::npos) << err;
}

class Pty {
 public:
  Pty() {
    master_ = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (master_ >= 0 && grantpt(master_) == 0 && unlockpt(master_) == 0) {
      slave_ = ptsname(master_);
    }
  }
  ~Pty() {
    if (master_ >= 0) close(master_);
  }
  int master() const { return master_; }
  const std::string& slave() const { return slave_; }

 private:
  int master_ = -1;
  std::string slave_;
};

TEST(Transport, SerialOverPseudoTerminal) {
  Pty pty;
  ASSERT_FALSE(pty.slave().empty());
  std::string err;
  auto serial = SerialTransport::open(pty.slave(), 115200, &err);
  ASSERT_TRUE(serial) << err;
  termios tio{};
  ASSERT_EQ(tcgetattr(serial->fd(), &tio), 0);
  EXPECT_EQ(cfgetospeed(&tio), static_cast<speed_t>(B115200));
  EXPECT_EQ(tio.c_cflag & CSIZE, static_cast<tcflag_t>(CS8));
  EXPECT_EQ(tio.c_lflag & ICANON, 0u);

  Bytes nothing(8);
  EXPECT_EQ(serial->read(nothing).status, IoStatus::kWouldBlock);
  // Bytes that a cooked terminal would alter (CR, NL, ^C, ^D) pass unchanged.
  const Bytes frame = bytes({'$', 'M', '<', 0x0d, 0x0a, 0x03, 0x04, 0x11, 0x13});
  ASSERT_EQ(serial->write(frame).status, IoStatus::kOk);
  Bytes got(64);
  pollfd p{pty.master(), POLLIN, 0};
  ASSERT_EQ(poll(&p, 1, kHangGuardMs), 1);
  const ssize_t n = read(pty.master(), got.data(), got.size());
  ASSERT_GT(n, 0);
  got.resize(static_cast<std::size_t>(n));
  EXPECT_EQ(got, frame);

  ASSERT_EQ(write(pty.master(), frame.data(), frame.size()), static_cast<ssize_t>(frame.size()));
  EXPECT_EQ(read_some(*serial), frame);
}

TEST(Transport, SerialRejectsBadBaudPathAndNonTerminal) {
  std::string err;
  EXPECT_FALSE(SerialTransport::open("/dev/null", 12345, &err));
  EXPECT_NE(err.find("baud"), std::string::npos);
  EXPECT_FALSE(SerialTransport::open("/nonexistent/tty", 115200, &err));
  EXPECT_FALSE(SerialTransport::open("/dev/null", 115200, &err));
  EXPECT_NE(err.find("not a terminal"), std::string::npos) << err;
  EXPECT_EQ(SerialTransport::speed_constant(921600), static_cast<unsigned>(B921600));
}

}  // namespace
}  // namespace loong::fcu
