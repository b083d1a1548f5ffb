#include "shipped_files.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace loong::cli {

namespace {

namespace fs = std::filesystem;

// Search order: $LOONG_DATA_DIR/<installed>, <exe dir>/../share/loong/<installed>, then the
// source tree the executable was built from. The last is returned even when it is missing, so
// the caller's "cannot open" error names a concrete path.
std::string find_shipped(const char* installed, const char* in_source_tree) {
  std::error_code ec;
  if (const char* dir = std::getenv("LOONG_DATA_DIR"); dir != nullptr && *dir != '\0') {
    const fs::path p = fs::path(dir) / installed;
    if (fs::exists(p, ec)) return p.string();
  }
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path p = exe.parent_path().parent_path() / "share" / "loong" / installed;
    if (fs::exists(p, ec)) return p.string();
  }
  return (fs::path(LOONG_SOURCE_DIR) / in_source_tree).string();
}

}  // namespace

std::string default_airframe_path() {
  return find_shipped("airframes/default.yaml", "airframes/default.yaml");
}

std::string super_map_path() {
  return find_shipped("maps/super_random_map_24_6635.pcd",
                      "../shared/data/maps/super_random_map_24_6635.pcd");
}

std::string timealloc_weights_path() {
  return find_shipped("weights/timealloc_mlp.bin", "runtime/trajectory/weights/timealloc_mlp.bin");
}

}  // namespace loong::cli
