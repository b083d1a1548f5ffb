#include "jit/compile_cache.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace loong::jit {

namespace fs = std::filesystem;

namespace {

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr ? std::string(v) : std::string();
}

// mkdir with 0700 where missing (each component of `dir` below an existing parent).
void make_private(const fs::path& dir) {
  if (::mkdir(dir.c_str(), 0700) != 0 && errno != EEXIST) {
    throw std::runtime_error("cannot create cache directory " + dir.string() + ": " +
                             std::generic_category().message(errno));
  }
}

std::string hex16(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

std::string manifest_text(std::uint64_t source_hash, const std::string& flags) {
  return "loong-jit-manifest 1\nsources " + hex16(source_hash) + "\nflags " + flags + "\n";
}

std::string read_small(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return {};
  std::string s(64 * 1024, '\0');
  in.read(s.data(), static_cast<std::streamsize>(s.size()));
  s.resize(static_cast<std::size_t>(in.gcount()));
  return s;
}

// FNV-1a 64 of a file's bytes (0 when it cannot be read).
std::uint64_t hash_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return 0;
  std::uint64_t h = 14695981039346656037ull;
  char buf[65536];
  while (in) {
    in.read(buf, sizeof buf);
    h = fnv1a(h, buf, static_cast<std::size_t>(in.gcount()));
  }
  return h;
}

}  // namespace

void require_private_dir(const fs::path& dir) {
  struct stat st {};
  if (::lstat(dir.c_str(), &st) != 0) {
    throw std::runtime_error("cache directory " + dir.string() + ": " +
                             std::generic_category().message(errno));
  }
  if (S_ISLNK(st.st_mode)) {
    throw std::runtime_error("cache directory " + dir.string() +
                             " is a symbolic link (refusing to load code from it)");
  }
  if (!S_ISDIR(st.st_mode))
    throw std::runtime_error("cache directory " + dir.string() + " is not a directory");
  if (st.st_uid != ::geteuid()) {
    throw std::runtime_error("cache directory " + dir.string() + " is owned by uid " +
                             std::to_string(st.st_uid) + ", not by this user (uid " +
                             std::to_string(::geteuid()) + "): refusing to load code from it");
  }
  if ((st.st_mode & 077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    throw std::runtime_error("cache directory " + dir.string() + " has mode " + mode +
                             " (group or others may write code into it; it must be 0700)");
  }
}

fs::path private_cache_dir(const std::string& leaf) {
  fs::path base;
  if (const std::string d = env("LOONG_CACHE_DIR"); !d.empty()) {
    base = d;
  } else if (const std::string x = env("XDG_CACHE_HOME"); !x.empty() && x[0] == '/') {
    base = fs::path(x) / "loong";
  } else if (const std::string h = env("HOME"); !h.empty() && h[0] == '/') {
    base = fs::path(h) / ".cache" / "loong";
  } else {
    base = fs::temp_directory_path() / ("loong-" + std::to_string(::geteuid()));
  }
  // The parents (e.g. ~/.cache) are ordinary directories; the loong directory and the leaf are
  // ours and private.
  std::error_code ec;
  fs::create_directories(base.parent_path(), ec);
  make_private(base);
  require_private_dir(base);
  const fs::path dir = base / leaf;
  make_private(dir);
  require_private_dir(dir);
  return dir;
}

std::uint64_t hash_source_folder(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".c" || ext == ".h")) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::uint64_t h = 14695981039346656037ull;
  for (const fs::path& f : files) {
    const std::string name = f.filename().string();
    h = fnv1a(h, name.data(), name.size() + 1);
    std::ifstream in(f, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    const std::string text = s.str();
    const std::uint64_t n = text.size();
    h = fnv1a(h, &n, sizeof n);
    h = fnv1a(h, text.data(), text.size());
  }
  return h;
}

fs::path unique_temp_path(const fs::path& path) {
  static std::atomic<unsigned long> counter{0};
  std::random_device rd;
  const std::uint64_t r = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
  return fs::path(path.string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                  std::to_string(counter.fetch_add(1)) + "-" + hex16(r));
}

fs::path cached_shared_object(const std::vector<fs::path>& sources, const fs::path& source_dir,
                              const fs::path& build_dir, const std::string& stem,
                              const CompileOptions& options) {
  const std::uint64_t src = hash_source_folder(source_dir);
  std::uint64_t h = src;
  for (const fs::path& s : sources) {
    const std::string n = s.filename().string();
    h = fnv1a(h, n.data(), n.size() + 1);
  }
  const std::string flags = compile_flags(options);
  h = fnv1a(h, flags.data(), flags.size());
  fs::create_directories(build_dir);
  const fs::path so = build_dir / (stem + "-" + hex16(h) + ".so");
  const fs::path manifest = so.string() + ".manifest";
  const std::string want = manifest_text(src, flags);
  std::error_code ec;
  if (fs::is_regular_file(fs::symlink_status(so, ec)) &&
      read_small(manifest) == want + "object " + hex16(hash_file(so)) + "\n") {
    return so;
  }
  const fs::path tmp = unique_temp_path(so);
  try {
    compile_shared_object(sources, tmp, options);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, so);
  const fs::path mtmp = unique_temp_path(manifest);
  {
    std::ofstream out(mtmp, std::ios::binary);
    out << want << "object " << hex16(hash_file(so)) << "\n";
    if (!out) throw std::runtime_error("cannot write " + mtmp.string());
  }
  fs::rename(mtmp, manifest);
  return so;
}

}  // namespace loong::jit
