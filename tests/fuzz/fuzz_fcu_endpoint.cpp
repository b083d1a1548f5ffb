// libFuzzer target: `loong fcu-bridge --endpoint` and `--protocol` (cli/fcu_endpoint). Contract:
// an accepted endpoint is a TCP/UDP one with a dotted IPv4 host and a port in 1..65535 (0 only
// when allowed), or a serial one with a device and a baud rate termios knows; anything else is a
// std::runtime_error.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "fcu/serial_transport.hpp"
#include "fcu_endpoint.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const bool any_port : {false, true}) {
    try {
      const loong::cli::FcuEndpoint e = loong::cli::parse_fcu_endpoint(text, any_port);
      if (e.kind == loong::cli::EndpointKind::kSerial) {
        LOONG_FUZZ_CHECK(!e.device.empty() && e.device.find('\0') == std::string::npos);
        LOONG_FUZZ_CHECK(loong::fcu::SerialTransport::speed_constant(e.baud) != 0);
      } else {
        LOONG_FUZZ_CHECK(!e.host.empty() && e.host.size() <= 15);
        LOONG_FUZZ_CHECK(e.host.find_first_not_of("0123456789.") == std::string::npos);
        LOONG_FUZZ_CHECK(any_port || e.port >= 1);
      }
    } catch (const std::runtime_error&) {
    }
  }
  try {
    const loong::cli::FcuProtocol p = loong::cli::parse_fcu_protocol(text);
    LOONG_FUZZ_CHECK(text == (p == loong::cli::FcuProtocol::kMsp ? "msp" : "mavlink"));
  } catch (const std::runtime_error&) {
  }
  return 0;
}
