#pragma once
// `--endpoint` of `loong fcu-bridge`: where the FCU is.
//   tcp:HOST:PORT      TCP client (Betaflight SITL serves MSP on 5761)
//   udp:HOST:PORT      UDP to the FCU (PX4 SITL's offboard port 14540; MAVLink)
//   serial:DEVICE:BAUD a serial line (termios), a standard baud rate
// HOST is a dotted IPv4 address (the transports are IPv4), PORT a decimal 1..65535 (0 only
// where allow_any_port: the simulator listening on a free port), BAUD one termios knows.
// Anything else throws std::runtime_error naming the option, the text and what was expected.
#include <cstdint>
#include <string>
#include <string_view>

namespace loong::cli {

enum class EndpointKind { kTcp, kUdp, kSerial };

struct FcuEndpoint {
  EndpointKind kind = EndpointKind::kTcp;
  std::string host;  // tcp / udp
  std::uint16_t port = 0;
  std::string device;  // serial
  int baud = 0;
};

FcuEndpoint parse_fcu_endpoint(std::string_view text, bool allow_any_port = false);

// "msp" | "mavlink"; throws otherwise.
enum class FcuProtocol { kMsp, kMavlink };
FcuProtocol parse_fcu_protocol(std::string_view text);

const char* to_string(EndpointKind k);

}  // namespace loong::cli
