#pragma once
// A loaded shared object (dlopen/dlsym), closed on destruction. Move-only.
#include <filesystem>
#include <string>

namespace loong::jit {

class SharedLibrary {
 public:
  SharedLibrary() = default;
  // Loads `path` (RTLD_NOW | RTLD_LOCAL); throws std::runtime_error with dlerror() on failure.
  explicit SharedLibrary(const std::filesystem::path& path);
  ~SharedLibrary();
  SharedLibrary(SharedLibrary&& other) noexcept;
  SharedLibrary& operator=(SharedLibrary&& other) noexcept;
  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;

  bool loaded() const { return handle_ != nullptr; }
  const std::filesystem::path& path() const { return path_; }
  // The symbol's address; throws std::runtime_error naming the symbol and the library.
  void* symbol(const std::string& name) const;
  template <class Fn>
  Fn* function(const std::string& name) const {
    return reinterpret_cast<Fn*>(symbol(name));
  }

 private:
  void* handle_ = nullptr;
  std::filesystem::path path_;
};

}  // namespace loong::jit
