// Code compiled at run time is as safe as code built ahead (issue 16, item 3): the cache of
// compiled objects is a private per-user directory; an object is loaded only when its recorded
// source hash and flags match; temporary files have unique names; in a sanitizer build the
// run-time compiled code carries the sanitizers (an out-of-bounds read in it is reported).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "jit/c_compiler.hpp"
#include "jit/compile_cache.hpp"
#include "jit/shared_library.hpp"
#include "solver/mpcc_solver.hpp"

namespace loong::jit {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& tag) {
  const fs::path d = fs::path(LOONG_BINARY_DIR) / "jit_cache_test" / tag;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
void write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}
std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
unsigned mode_of(const fs::path& p) {
  struct stat st {};
  EXPECT_EQ(::lstat(p.c_str(), &st), 0);
  return st.st_mode & 07777;
}
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// LOONG_CACHE_DIR for the scope of one test.
struct CacheEnv {
  explicit CacheEnv(const fs::path& dir) { ::setenv("LOONG_CACHE_DIR", dir.c_str(), 1); }
  ~CacheEnv() { ::unsetenv("LOONG_CACHE_DIR"); }
};

TEST(PrivateCacheDir, IsCreated0700AndRefusedWhenOpenLinkedOrForeign) {
  const fs::path base = scratch("private") / "loong";
  CacheEnv env(base);
  const fs::path dir = private_cache_dir("solvers");
  EXPECT_EQ(dir, base / "solvers");
  EXPECT_EQ(mode_of(base), 0700u);
  EXPECT_EQ(mode_of(dir), 0700u);
  EXPECT_EQ(private_cache_dir("solvers"), dir) << "an existing private directory is reused";

  ::chmod(dir.c_str(), 0775);
  EXPECT_NE(error_of([] { private_cache_dir("solvers"); }).find("has mode 0775"),
            std::string::npos);
  ::chmod(dir.c_str(), 0700);

  const fs::path elsewhere = scratch("private_target");
  ::chmod(elsewhere.c_str(), 0700);
  fs::remove_all(dir);
  fs::create_directory_symlink(elsewhere, dir);
  EXPECT_NE(error_of([] { private_cache_dir("solvers"); }).find("is a symbolic link"),
            std::string::npos);
  fs::remove(dir);

  if (::geteuid() == 0) {  // root can hand the directory to someone else
    fs::create_directory(dir);
    ::chmod(dir.c_str(), 0700);
    ASSERT_EQ(::chown(dir.c_str(), 65534, 65534), 0);
    EXPECT_NE(error_of([] { private_cache_dir("solvers"); }).find("not by this user"),
              std::string::npos);
  }
}

TEST(PrivateCacheDir, DefaultSolverCacheIsNotTheSharedTempFolder) {
  const fs::path home = scratch("home");
  const char* old_home = std::getenv("HOME");
  const std::string saved = old_home ? old_home : "";
  ::unsetenv("LOONG_CACHE_DIR");
  ::unsetenv("XDG_CACHE_HOME");
  ::setenv("HOME", home.c_str(), 1);
  const fs::path dir = private_cache_dir("solvers");
  EXPECT_EQ(dir, home / ".cache" / "loong" / "solvers");
  EXPECT_EQ(mode_of(dir), 0700u);
  if (old_home) ::setenv("HOME", saved.c_str(), 1);
}

// A one-function folder: int f(const int* p, int i) { return p[i]; }
fs::path tiny_folder(const fs::path& d, const std::string& body = "return p[i];") {
  write(d / "tiny.h", "int tiny_get(const int* p, int i);\n");
  write(d / "tiny.c", "#include \"tiny.h\"\nint tiny_get(const int* p, int i) { " + body + " }\n");
  return d / "tiny.c";
}

TEST(CompileCache, LoadsOnlyWhenTheRecordedSourceHashAndFlagsMatch) {
  const fs::path src = scratch("cache_src"), build = scratch("cache_build");
  const fs::path c = tiny_folder(src);
  CompileOptions o;
  o.include_dirs = {src};
  const fs::path so = cached_shared_object({c}, src, build, "tiny", o);
  ASSERT_TRUE(fs::exists(so));
  const std::string manifest = read(so.string() + ".manifest");
  EXPECT_NE(manifest.find("flags " + compile_flags(o)), std::string::npos) << manifest;
  const auto built = fs::last_write_time(so);

  // Same sources and flags: the cached object, not rebuilt.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(cached_shared_object({c}, src, build, "tiny", o), so);
  EXPECT_EQ(fs::last_write_time(so), built);

  // A tampered manifest (or an object planted without one) is not trusted: rebuilt.
  write(so.string() + ".manifest", "loong-jit-manifest 1\nsources 0\nflags x\n");
  write(so, "not an object");
  EXPECT_EQ(cached_shared_object({c}, src, build, "tiny", o), so);
  EXPECT_EQ(read(so.string() + ".manifest"), manifest);
  SharedLibrary lib(so);  // a real object again
  EXPECT_NE(lib.symbol("tiny_get"), nullptr);

  // Changed source or header, changed flags: another object.
  tiny_folder(src, "return p[i] + 1;");
  const fs::path so2 = cached_shared_object({c}, src, build, "tiny", o);
  EXPECT_NE(so2, so);
  write(src / "tiny.h", "int tiny_get(const int* p, int i); /* edited */\n");
  const fs::path so3 = cached_shared_object({c}, src, build, "tiny", o);
  EXPECT_NE(so3, so2);
  CompileOptions o2 = o;
  o2.optimisation = "-O0";
  EXPECT_NE(cached_shared_object({c}, src, build, "tiny", o2), so3);
  // No temporary file is left behind.
  for (const auto& e : fs::directory_iterator(build))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(CompileCache, TemporaryNamesAreUnique) {
  std::set<std::string> names;
  for (int i = 0; i < 1000; ++i) names.insert(unique_temp_path("/x/y.so").string());
  EXPECT_EQ(names.size(), 1000u);
  EXPECT_NE(names.begin()->find(".tmp-" + std::to_string(::getpid()) + "-"), std::string::npos);
}

// The solver cache: an object replaced under a solver's name (the manifest left as it was) is
// not loaded but rebuilt; an edited source is compiled, never answered by the old object.
TEST(CompileCache, MpccSolverIgnoresPlantedObjectsAndStaleObjects) {
  const fs::path work = scratch("solver_cache");
  fs::path folder;
  {
    solver::MpccSolver s =
        solver::MpccSolver::from_airframe(LOONG_SOURCE_DIR "/airframes/default.yaml", work);
    EXPECT_EQ(s.nx(), 19);
  }
  for (const auto& e : fs::directory_iterator(work)) folder = e.path();
  ASSERT_TRUE(fs::is_directory(folder));
  int objects = 0;
  for (const auto& e : fs::directory_iterator(folder)) {
    if (e.path().extension() == ".so") {
      write(e.path(), "planted");
      ++objects;
    }
  }
  ASSERT_EQ(objects, 1);
  {
    solver::MpccSolver s = solver::MpccSolver::from_generated_dir(folder, "loong_default");
    EXPECT_EQ(s.nx(), 19) << "rebuilt, not the planted file";
  }
  write(folder / "loong_default_ocp.c", "#error edited\n");
  const std::string e =
      error_of([&] { (void)solver::MpccSolver::from_generated_dir(folder, "loong_default"); });
  EXPECT_NE(e.find("#error edited"), std::string::npos) << "the edited source was compiled: " << e;
}

TEST(RunTimeCompiledCode, CarriesTheSanitizersOfTheBuild) {
#ifdef LOONG_TEST_SANITIZED
  EXPECT_NE(compile_flags({}).find("-fsanitize=address,undefined"), std::string::npos);
  const fs::path src = scratch("asan_src"), build = scratch("asan_build");
  const fs::path c = tiny_folder(src);
  CompileOptions o;
  o.include_dirs = {src};
  const fs::path so = cached_shared_object({c}, src, build, "tiny", o);
  SharedLibrary lib(so);
  auto* get = lib.function<int(const int*, int)>("tiny_get");
  int* p = static_cast<int*>(std::malloc(4 * sizeof(int)));
  p[0] = p[1] = p[2] = p[3] = 1;
  EXPECT_EQ(get(p, 3), 1);
  // One past the end of the heap block: AddressSanitizer in the run-time compiled code.
  EXPECT_DEATH((void)get(p, 4), "AddressSanitizer: heap-buffer-overflow");
  std::free(p);
#else
  EXPECT_EQ(compile_flags({}).find("-fsanitize"), std::string::npos)
      << "a build without sanitizers compiles run-time code without them";
#endif
}

}  // namespace
}  // namespace loong::jit
