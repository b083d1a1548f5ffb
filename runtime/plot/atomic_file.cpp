#include "plot/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>
#include <stdexcept>

namespace loong::plot {

void write_file_atomically(const std::string& path, std::string_view content) {
  // Same directory as the target, so the rename stays on one file system and is atomic; pid,
  // a per-process counter and random bits keep concurrent writers (processes or threads) from
  // sharing a temporary, and "x" (O_EXCL) never opens one that exists.
  static std::atomic<unsigned long> counter{0};
  std::random_device rd;
  const std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "." +
                          std::to_string(counter.fetch_add(1)) + "." + std::to_string(rd());
  std::FILE* f = std::fopen(tmp.c_str(), "wbx");
  if (!f)
    throw std::runtime_error(path + ": cannot create temporary file " + tmp + ": " +
                             std::strerror(errno));
  const bool wrote = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  const bool closed = std::fclose(f) == 0;
  if (!wrote || !closed) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": write to temporary file failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename temporary file into place: " + ec.message());
  }
}

}  // namespace loong::plot
