#include "jit/c_compiler.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace loong::jit {
namespace {

// Single-quoted for the shell. Built with append() only: gcc 12 at -O2 reports a false
// -Wrestrict on `std::string + const char*` chains here.
std::string quoted(const std::string& s) {
  std::string out;
  out.reserve(s.size() + 2);
  out.push_back('\'');
  for (char c : s) {
    if (c == '\'') {
      out.append("'\\''");
    } else {
      out.push_back(c);
    }
  }
  out.push_back('\'');
  return out;
}

}  // namespace

std::string run_command(const std::string& command) {
  std::string out;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot run: " + command);
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) out += buf;
  const int rc = pclose(pipe);
  if (rc != 0) {
    throw std::runtime_error("command failed (exit " + std::to_string(rc) + "): " + command + "\n" +
                             out);
  }
  return out;
}

const char* build_sanitizer_flags() {
#ifdef LOONG_JIT_SANITIZE_FLAGS
  return LOONG_JIT_SANITIZE_FLAGS;
#else
  return "";
#endif
}

std::string compile_flags(const CompileOptions& options) {
  std::string compiler = options.compiler;
  if (const char* env = std::getenv("LOONG_CC"); env != nullptr && *env != '\0') compiler = env;
  std::string cmd = compiler;
  cmd.append(" -std=c99 -Wall -Wextra -pedantic -Werror -fPIC -shared ");
  cmd.append(options.optimisation);
  for (const auto& dir : options.include_dirs) cmd.append(" -I").append(quoted(dir.string()));
  for (const auto& def : options.defines) cmd.append(" -D").append(quoted(def));
  if (!options.extra_flags.empty()) cmd.append(" ").append(options.extra_flags);
  // A sanitizer build checks run-time compiled code like the code built ahead.
  if (*build_sanitizer_flags() != '\0') cmd.append(" ").append(build_sanitizer_flags());
  return cmd;
}

void compile_shared_object(const std::vector<std::filesystem::path>& sources,
                           const std::filesystem::path& output, const CompileOptions& options) {
  if (sources.empty()) throw std::invalid_argument("compile_shared_object: no sources");
  std::string cmd = compile_flags(options);
  for (const auto& src : sources) cmd.append(" ").append(quoted(src.string()));
  cmd.append(" -o ").append(quoted(output.string())).append(" -lm");
  run_command(cmd);
}

}  // namespace loong::jit
