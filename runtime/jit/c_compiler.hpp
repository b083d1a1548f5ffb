#pragma once
// Runs the system C compiler on generated sources. The flags are the product's promise for
// generated code (C99, -Wall -Wextra -pedantic -Werror), so a run-time build also re-checks it.
#include <filesystem>
#include <string>
#include <vector>

namespace loong::jit {

struct CompileOptions {
  std::string compiler = "cc";  // or $LOONG_CC when set
  std::string optimisation = "-O2";
  std::vector<std::filesystem::path> include_dirs;
  std::vector<std::string> defines;  // NAME or NAME=VALUE
  std::string extra_flags;           // appended verbatim
};

// Compiles and links `sources` into the shared object `output` (-shared -fPIC, -lm). Throws
// std::runtime_error with the compiler's output when it fails.
void compile_shared_object(const std::vector<std::filesystem::path>& sources,
                           const std::filesystem::path& output, const CompileOptions& options = {});

// The sanitizer flags this program was built with (a LOONG_SANITIZE build: ASan + UBSan, as in
// cmake/LoongCompilerOptions.cmake), appended to every run-time compile; "" otherwise.
const char* build_sanitizer_flags();

// Runs a shell command, returns its stdout+stderr; throws std::runtime_error (with the output)
// on a non-zero exit status.
std::string run_command(const std::string& command);

}  // namespace loong::jit
