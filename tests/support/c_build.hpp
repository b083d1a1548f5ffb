#pragma once
// Test support: compiles emitted C with the strict flags the product promises
// (-std=c99 -Wall -Wextra -pedantic -Werror), loads it as a shared object and looks up symbols.
#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace loong::test {

inline std::string run_capture(const std::string& cmd) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) throw std::runtime_error("cannot run: " + cmd);
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  int rc = pclose(p);
  if (rc != 0)
    throw std::runtime_error("command failed (" + std::to_string(rc) + "): " + cmd + "\n" + out);
  return out;
}

inline const std::string kStrictC = "cc -std=c99 -Wall -Wextra -pedantic -Werror";
inline const std::string kStrictCxx = "c++ -x c++ -Wall -Wextra -pedantic -Werror";

// Compiles sources (space separated) into an object file; returns its path.
inline std::filesystem::path compile_object(const std::string& compiler,
                                            const std::filesystem::path& source,
                                            const std::filesystem::path& obj,
                                            const std::string& extra = "") {
  run_capture(compiler + " -O2 -fPIC " + extra + " -c " + source.string() + " -o " + obj.string());
  return obj;
}

// Undefined symbols of an object file (what it needs from libraries).
inline std::string undefined_symbols(const std::filesystem::path& obj) {
  return run_capture("nm -u " + obj.string());
}

class SharedObject {
 public:
  SharedObject(const std::filesystem::path& source, const std::filesystem::path& so,
               const std::string& extra = "") {
    run_capture(kStrictC + " -O2 -fPIC -shared " + extra + " " + source.string() + " -o " +
                so.string() + " -lm");
    handle_ = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle_) throw std::runtime_error(std::string("dlopen: ") + dlerror());
  }
  ~SharedObject() {
    if (handle_) dlclose(handle_);
  }
  SharedObject(const SharedObject&) = delete;
  SharedObject& operator=(const SharedObject&) = delete;

  template <class Fn>
  Fn* get(const std::string& name) const {
    void* p = dlsym(handle_, name.c_str());
    if (!p) throw std::runtime_error("dlsym: no symbol " + name);
    return reinterpret_cast<Fn*>(p);
  }

 private:
  void* handle_ = nullptr;
};

// A fresh scratch folder under the build tree for one test.
inline std::filesystem::path scratch_dir(const std::string& name) {
  auto d = std::filesystem::path(LOONG_BINARY_DIR) / "test-scratch" / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace loong::test
