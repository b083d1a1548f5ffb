#include "fcu_endpoint.hpp"

#include <arpa/inet.h>

#include <charconv>
#include <stdexcept>

#include "fcu/serial_transport.hpp"

namespace loong::cli {
namespace {

constexpr const char* kForm = "tcp:HOST:PORT, udp:HOST:PORT or serial:DEVICE:BAUD";

[[noreturn]] void fail(std::string_view text, const std::string& why) {
  throw std::runtime_error("--endpoint '" + std::string(text) + "': " + why + " (expected " +
                           kForm + ")");
}

// A decimal number with no sign, blanks or trailing text, within [lo, hi].
bool parse_uint(std::string_view s, long lo, long hi, long& out) {
  if (s.empty() || s.size() > 9) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc{} && end == s.data() + s.size() && out >= lo && out <= hi;
}

}  // namespace

FcuEndpoint parse_fcu_endpoint(std::string_view text, bool allow_any_port) {
  const std::size_t c1 = text.find(':');
  const std::size_t c2 = text.rfind(':');
  if (c1 == std::string_view::npos || c1 == c2) fail(text, "needs KIND:ADDRESS:NUMBER");
  const std::string_view kind = text.substr(0, c1);
  const std::string_view middle = text.substr(c1 + 1, c2 - c1 - 1);
  const std::string_view number = text.substr(c2 + 1);
  FcuEndpoint e;
  if (kind == "tcp" || kind == "udp") {
    e.kind = kind == "tcp" ? EndpointKind::kTcp : EndpointKind::kUdp;
    in_addr addr{};
    const std::string host(middle);
    // Digits and dots only: inet_pton reads a C string, so "1.2.3.4\0junk" would pass it.
    const bool dotted =
        host.find_first_not_of("0123456789.") == std::string::npos && host.size() <= 15;
    if (!dotted || ::inet_pton(AF_INET, host.c_str(), &addr) != 1)
      fail(text, "'" + host + "' is not a dotted IPv4 address");
    long port = 0;
    if (!parse_uint(number, allow_any_port ? 0 : 1, 65535, port))
      fail(text, "port '" + std::string(number) + "' is not a number in " +
                     (allow_any_port ? "0" : "1") + "..65535");
    e.host = host;
    e.port = static_cast<std::uint16_t>(port);
  } else if (kind == "serial") {
    e.kind = EndpointKind::kSerial;
    if (middle.empty()) fail(text, "no serial device");
    for (const char ch : middle)  // a path for open(): no NUL, no control characters
      if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f)
        fail(text, "the serial device has a control character");
    long baud = 0;
    if (!parse_uint(number, 1, 100000000, baud) ||
        fcu::SerialTransport::speed_constant(static_cast<int>(baud)) == 0)
      fail(text, "baud rate '" + std::string(number) + "' is not a standard rate");
    e.device = std::string(middle);
    e.baud = static_cast<int>(baud);
  } else {
    fail(text, "unknown kind '" + std::string(kind) + "'");
  }
  return e;
}

FcuProtocol parse_fcu_protocol(std::string_view text) {
  if (text == "msp") return FcuProtocol::kMsp;
  if (text == "mavlink") return FcuProtocol::kMavlink;
  throw std::runtime_error("--protocol must be 'msp' or 'mavlink', got '" + std::string(text) +
                           "'");
}

const char* to_string(EndpointKind k) {
  switch (k) {
    case EndpointKind::kTcp:
      return "tcp";
    case EndpointKind::kUdp:
      return "udp";
    case EndpointKind::kSerial:
      return "serial";
  }
  return "?";
}

}  // namespace loong::cli
