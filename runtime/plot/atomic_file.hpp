// Writes a whole file so that readers see either the old or the new content, never a mix:
// the bytes go to a temporary file in the same directory, which is then renamed over `path`.
#pragma once

#include <string>
#include <string_view>

namespace loong::plot {

// Throws std::runtime_error naming `path` and the failing step.
void write_file_atomically(const std::string& path, std::string_view content);

}  // namespace loong::plot
