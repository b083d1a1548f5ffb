#pragma once
// Generated C compiled at run time (runtime/jit: strict C99 flags + dlopen) and looked up by
// name, with the scratch size each function declares in its module's JSON metadata. How
// `loong validate` runs the *generated C* of any airframe (never the interpreter).
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "jit/shared_library.hpp"

namespace loong::validation {

using GeneratedFn = int (*)(const double* const* in, double* const* out, double* work);

// One emitted function plus its own scratch buffer: calls are not thread-safe.
class CFunction {
 public:
  CFunction() = default;
  CFunction(std::string name, GeneratedFn fn, int work_size);
  // Calls the function; throws std::runtime_error naming it on a non-zero return code.
  void operator()(const double* const* in, double* const* out) const;
  const std::string& name() const { return name_; }
  bool valid() const { return fn_ != nullptr; }

 private:
  std::string name_;
  GeneratedFn fn_ = nullptr;
  mutable std::vector<double> work_;
};

class CompiledCode {
 public:
  // Compiles the compile units `units` of `dir` (every .c file when empty; headers found in
  // `dir`) into build_dir/<folder name>.so and loads it. Work sizes come from every
  // <module>.json in `dir`. Throws std::runtime_error with the compiler output, or naming the
  // missing folder or unit.
  static CompiledCode compile_folder(const std::filesystem::path& dir,
                                     const std::filesystem::path& build_dir,
                                     const std::vector<std::string>& units = {},
                                     const std::string& optimisation = "-O1");

  bool has(const std::string& name) const;
  // The function `name`; throws std::runtime_error naming the function and the library.
  CFunction function(const std::string& name) const;
  void* symbol(const std::string& name) const { return library_->symbol(name); }
  const std::shared_ptr<jit::SharedLibrary>& library() const { return library_; }

 private:
  std::shared_ptr<jit::SharedLibrary> library_;
  std::map<std::string, int> work_sizes_;
};

}  // namespace loong::validation
