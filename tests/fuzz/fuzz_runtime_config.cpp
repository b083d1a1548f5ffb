// libFuzzer target: the runtime-config reader (`--config FILE`). Contract: a config or a
// RuntimeConfigError; nothing else escapes, nothing crashes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "config/runtime_config.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto c = loong::config::parse_runtime_config(text, "fuzz.yaml");
    LOONG_FUZZ_CHECK(std::isfinite(c.frontend.window) && c.frontend.z_min < c.frontend.z_max);
  } catch (const loong::config::RuntimeConfigError&) {
  }
  return 0;
}
