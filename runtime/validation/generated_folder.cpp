#include "validation/generated_folder.hpp"

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "solver/solver_codegen.hpp"

namespace loong::validation {

namespace fs = std::filesystem;

namespace {

constexpr std::uintmax_t kMaxFileBytes = 64u << 20;

[[noreturn]] void fail(const fs::path& dir, const std::string& what) {
  throw std::runtime_error("--generated " + dir.string() + ": " + what);
}

std::string read_checked(const fs::path& dir, const fs::path& file) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(file, ec);
  if (ec || !fs::exists(st)) fail(dir, "has no " + file.filename().string());
  if (!fs::is_regular_file(st)) fail(dir, file.filename().string() + " is not a regular file");
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) fail(dir, "cannot read " + file.filename().string() + ": " + ec.message());
  if (size > kMaxFileBytes) {
    fail(dir, file.filename().string() + " is " + std::to_string(size) + " bytes (limit " +
                  std::to_string(kMaxFileBytes) + ")");
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  if (!in && !in.eof()) fail(dir, "cannot read " + file.filename().string());
  return s.str();
}

// "#define NAME VALUE" lines in file order (VALUE without a trailing /* comment */, spaces
// trimmed); a name defined twice keeps every value, joined by " | " (so a changed second
// definition differs).
std::vector<std::pair<std::string, std::string>> defines(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::map<std::string, std::size_t> at;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::size_t i = line.find_first_not_of(" \t");
    if (i == std::string::npos || line.compare(i, 7, "#define") != 0) continue;
    i = line.find_first_not_of(" \t", i + 7);
    if (i == std::string::npos) continue;
    std::size_t e = i;
    while (e < line.size() && line[e] != ' ' && line[e] != '\t') ++e;
    std::string name = line.substr(i, e - i), value = line.substr(e);
    if (const std::size_t c = value.find("/*"); c != std::string::npos) value.resize(c);
    const std::size_t a = value.find_first_not_of(" \t"), b = value.find_last_not_of(" \t\r");
    value = a == std::string::npos ? std::string() : value.substr(a, b - a + 1);
    const auto [it, fresh] = at.emplace(name, out.size());
    if (fresh) {
      out.emplace_back(name, value);
    } else {
      out[it->second].second += " | " + value;
    }
  }
  return out;
}

// The two values around their first difference (long sparsity patterns differ deep inside).
std::string difference(const std::string& got, const std::string& want) {
  if (got.size() <= 60 && want.size() <= 60) return got + ", the airframe's is " + want;
  std::size_t i = 0;
  while (i < got.size() && i < want.size() && got[i] == want[i]) ++i;
  const std::size_t from = i > 20 ? i - 20 : 0;
  const auto part = [&](const std::string& v) {
    return (from > 0 ? "..." : "") + v.substr(from, 50) + (from + 50 < v.size() ? "..." : "");
  };
  return part(got) + ", the airframe's is " + part(want) + " (from character " +
         std::to_string(from) + ")";
}

void compare_defines(const fs::path& dir, const std::string& file, const std::string& got_text,
                     const std::string& want_text) {
  const auto got = defines(got_text), want = defines(want_text);
  std::map<std::string, std::string> got_map(got.begin(), got.end()),
      want_map(want.begin(), want.end());
  for (const auto& [name, value] : want) {
    const auto it = got_map.find(name);
    if (it == got_map.end())
      fail(dir, file + ": " + name + " is not defined (not this airframe's code)");
    if (it->second != value) {
      fail(dir, file + ": " + name + " is " + difference(it->second, value) +
                    " (generated for another airframe, or edited)");
    }
  }
  for (const auto& [name, value] : got) {
    if (want_map.count(name) == 0) fail(dir, file + ": unexpected #define " + name);
  }
}

nlohmann::json parse_json(const fs::path& dir, const std::string& file, const std::string& text) {
  try {
    return nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    fail(dir, file + ": not valid JSON (" + e.what() + ")");
  }
}

// The parts of one function's metadata that decide memory use: inputs, output shapes and
// patterns, work size.
nlohmann::json shape_of(const nlohmann::json& f) {
  nlohmann::json s;
  s["work_size"] = f.value("work_size", nlohmann::json());
  s["inputs"] = f.value("inputs", nlohmann::json());
  nlohmann::json outs = nlohmann::json::array();
  if (f.contains("outputs") && f["outputs"].is_array()) {
    for (const auto& o : f["outputs"]) {
      if (!o.is_object()) {
        outs.push_back(o);
        continue;
      }
      nlohmann::json k;
      for (const char* key : {"name", "rows", "cols", "nnz", "colptr", "rowind"})
        k[key] = o.value(key, nlohmann::json());
      outs.push_back(k);
    }
  }
  s["outputs"] = outs;
  return s;
}

std::map<std::string, nlohmann::json> functions_of(const fs::path& dir, const std::string& file,
                                                   const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("functions") || !j["functions"].is_array())
    fail(dir, file + ": no \"functions\" list");
  std::map<std::string, nlohmann::json> out;
  for (const auto& f : j["functions"]) {
    if (!f.is_object() || !f.contains("name") || !f["name"].is_string())
      fail(dir, file + ": a function entry without a name");
    const std::string name = f["name"].get<std::string>();
    if (!out.emplace(name, shape_of(f)).second) fail(dir, file + ": function " + name + " twice");
  }
  return out;
}

void compare_metadata(const fs::path& dir, const std::string& file, const std::string& got_text,
                      const std::string& want_text) {
  const auto got = functions_of(dir, file, parse_json(dir, file, got_text));
  const auto want = functions_of(dir, file, parse_json(dir, file, want_text));
  for (const auto& [name, shape] : want) {
    const auto it = got.find(name);
    if (it == got.end()) fail(dir, file + ": no function " + name);
    for (const char* key : {"work_size", "inputs", "outputs"}) {
      if (it->second[key] != shape[key]) {
        fail(dir, file + ": function " + name + ": " + key + " " +
                      difference(it->second[key].dump(), shape[key].dump()) +
                      " (generated for another airframe, or edited)");
      }
    }
  }
  for (const auto& [name, shape] : got) {
    if (want.count(name) == 0) fail(dir, file + ": unexpected function " + name);
  }
}

std::vector<std::string> metadata_files(const std::string& name) {
  return {name + "_model.json", name + "_ocp.json"};
}

}  // namespace

void generate_folder(const airframe::Airframe& af, const fs::path& dir) {
  generate_solver_code(af).write(dir);
}

void check_generated_folder(const fs::path& dir, const fs::path& expected_dir,
                            const std::string& name) {
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(dir, ec)) && !fs::is_directory(dir, ec))
    fail(dir, "is not a folder");
  std::set<std::string> expected_files;
  for (const auto& e : fs::directory_iterator(expected_dir))
    if (e.is_regular_file()) expected_files.insert(e.path().filename().string());
  for (const std::string& f : expected_files) {
    const std::string got = read_checked(dir, dir / f);
    if (f == name + "_model.h" || f == name + "_ocp.h" || f == name + "_config.h" ||
        f == name + "_solver.h") {
      compare_defines(dir, f, got, read_checked(expected_dir, expected_dir / f));
    }
  }
  for (const std::string& f : metadata_files(name)) {
    compare_metadata(dir, f, read_checked(dir, dir / f),
                     read_checked(expected_dir, expected_dir / f));
  }
}

void check_generated_symbols(const CompiledCode& code, const fs::path& dir,
                             const fs::path& expected_dir, const std::string& name) {
  for (const std::string& f : metadata_files(name)) {
    const auto fns = functions_of(
        expected_dir, f, parse_json(expected_dir, f, read_checked(expected_dir, expected_dir / f)));
    for (const auto& [fn, shape] : fns) {
      if (!code.has(fn))
        fail(dir, "the compiled code exports no " + fn + " (declared in " + f + ")");
      if (!code.has(fn + "_sparsity_out"))
        fail(dir, "the compiled code exports no " + fn + "_sparsity_out");
    }
  }
  if (!code.has(name + "_interface"))
    fail(dir, "the compiled code exports no " + name + "_interface");
}

CompiledCode compile_generated_folder(const fs::path& dir, const std::string& name,
                                      const fs::path& build_dir, const std::string& optimisation) {
  return CompiledCode::compile_folder(
      dir, build_dir, {name + "_model.c", name + "_ocp.c", name + "_solver.c"}, optimisation);
}

}  // namespace loong::validation
