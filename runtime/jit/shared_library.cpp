#include "jit/shared_library.hpp"

#include <dlfcn.h>

#include <stdexcept>
#include <utility>

namespace loong::jit {

SharedLibrary::SharedLibrary(const std::filesystem::path& path) : path_(path) {
  handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle_ == nullptr) {
    const char* err = dlerror();
    throw std::runtime_error("cannot load " + path.string() + ": " + (err ? err : "unknown"));
  }
}

SharedLibrary::~SharedLibrary() {
  if (handle_ != nullptr) dlclose(handle_);
}

SharedLibrary::SharedLibrary(SharedLibrary&& other) noexcept
    : handle_(std::exchange(other.handle_, nullptr)), path_(std::move(other.path_)) {}

SharedLibrary& SharedLibrary::operator=(SharedLibrary&& other) noexcept {
  if (this != &other) {
    if (handle_ != nullptr) dlclose(handle_);
    handle_ = std::exchange(other.handle_, nullptr);
    path_ = std::move(other.path_);
  }
  return *this;
}

void* SharedLibrary::symbol(const std::string& name) const {
  if (handle_ == nullptr) throw std::runtime_error("symbol " + name + ": no library loaded");
  dlerror();
  void* p = dlsym(handle_, name.c_str());
  if (p == nullptr) {
    throw std::runtime_error("no symbol " + name + " in " + path_.string());
  }
  return p;
}

}  // namespace loong::jit
