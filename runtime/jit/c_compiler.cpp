#include "jit/c_compiler.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace loong::jit {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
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

void compile_shared_object(const std::vector<std::filesystem::path>& sources,
                           const std::filesystem::path& output, const CompileOptions& options) {
  if (sources.empty()) throw std::invalid_argument("compile_shared_object: no sources");
  std::string compiler = options.compiler;
  if (const char* env = std::getenv("LOONG_CC"); env != nullptr && *env != '\0') compiler = env;
  std::string cmd =
      compiler + " -std=c99 -Wall -Wextra -pedantic -Werror -fPIC -shared " + options.optimisation;
  for (const auto& dir : options.include_dirs) cmd += " -I" + quoted(dir.string());
  for (const auto& def : options.defines) cmd += " -D" + quoted(def);
  if (!options.extra_flags.empty()) cmd += " " + options.extra_flags;
  for (const auto& src : sources) cmd += " " + quoted(src.string());
  cmd += " -o " + quoted(output.string()) + " -lm";
  run_command(cmd);
}

}  // namespace loong::jit
