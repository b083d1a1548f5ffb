#include "validation/compiled_code.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "jit/c_compiler.hpp"

namespace loong::validation {

CFunction::CFunction(std::string name, GeneratedFn fn, int work_size)
    : name_(std::move(name)), fn_(fn), work_(static_cast<std::size_t>(std::max(work_size, 1))) {}

void CFunction::operator()(const double* const* in, double* const* out) const {
  if (fn_ == nullptr) throw std::runtime_error("generated function '" + name_ + "' not loaded");
  const int code = fn_(in, out, work_.data());
  if (code != 0) {
    throw std::runtime_error("generated function '" + name_ + "' returned " + std::to_string(code));
  }
}

CompiledCode CompiledCode::compile_folder(const std::filesystem::path& dir,
                                          const std::filesystem::path& build_dir,
                                          const std::vector<std::string>& units,
                                          const std::string& optimisation) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) {
    throw std::runtime_error("generated code folder '" + dir.string() + "' does not exist");
  }
  std::vector<fs::path> sources, metadata;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (units.empty() && entry.path().extension() == ".c") sources.push_back(entry.path());
    if (entry.path().extension() == ".json") metadata.push_back(entry.path());
  }
  for (const std::string& u : units) {
    if (!fs::exists(dir / u)) {
      throw std::runtime_error("generated code folder '" + dir.string() + "' has no " + u);
    }
    sources.push_back(dir / u);
  }
  if (sources.empty()) {
    throw std::runtime_error("generated code folder '" + dir.string() + "' holds no .c file");
  }
  std::sort(sources.begin(), sources.end());
  CompiledCode code;
  for (const fs::path& m : metadata) {
    nlohmann::json j;
    try {
      std::ifstream(m) >> j;
    } catch (const std::exception& e) {
      throw std::runtime_error("cannot read metadata '" + m.string() + "': " + e.what());
    }
    if (!j.is_object() || !j.contains("functions")) continue;
    for (const auto& f : j["functions"]) {
      code.work_sizes_[f.at("name").get<std::string>()] = f.at("work_size").get<int>();
    }
  }
  fs::create_directories(build_dir);
  jit::CompileOptions options;
  options.optimisation = optimisation;
  options.include_dirs = {dir};
  const fs::path so = build_dir / (dir.filename().string() + ".so");
  jit::compile_shared_object(sources, so, options);
  code.library_ = std::make_shared<jit::SharedLibrary>(so);
  return code;
}

bool CompiledCode::has(const std::string& name) const {
  if (!library_) return false;
  // SharedLibrary::symbol throws on a missing symbol; probing through it keeps one code path.
  try {
    (void)library_->symbol(name);
    return true;
  } catch (const std::runtime_error&) {
    return false;
  }
}

CFunction CompiledCode::function(const std::string& name) const {
  if (!library_) throw std::runtime_error("no library loaded for '" + name + "'");
  auto fn = reinterpret_cast<GeneratedFn>(library_->symbol(name));
  const auto it = work_sizes_.find(name);
  if (it == work_sizes_.end()) {
    throw std::runtime_error("generated function '" + name +
                             "' has no work_size in the folder's JSON metadata");
  }
  return CFunction(name, fn, it->second);
}

}  // namespace loong::validation
