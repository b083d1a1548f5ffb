// `loong generate`: emit the C code of an airframe's solver (model, stage functions, SQP-RTI).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "airframe/airframe.hpp"
#include "commands.hpp"
#include "jit/compile_cache.hpp"
#include "model_codegen.hpp"
#include "plot/atomic_file.hpp"
#include "solver/solver_codegen.hpp"

namespace loong::cli {

namespace {

nlohmann::json summary_json(const SolverCodegenResult& r) {
  nlohmann::json j;
  j["name"] = r.name;
  j["model"] = r.model.module.metadata();
  j["ocp"] = r.ocp.metadata();
  j["compile_units"] = r.compile_units();
  nlohmann::json files = nlohmann::json::array();
  for (const auto& f : r.files) files.push_back(f.first);
  j["files"] = files;
  j["generation_seconds"] = r.seconds;
  return j;
}

void print_function_rows(const codegen::CModule& module, std::ostream& os) {
  for (const auto& f : module.functions()) {
    int nnz = 0;
    for (const auto& s : f.output_sparsity) nnz += s.nnz();
    os << fmt::format("{:<24} {:>8} {:>12} {:>16.0f} {:>8.3f}\n", f.name, nnz, f.ops.shared,
                      f.ops.tree,
                      f.ops.tree > 0 ? static_cast<double>(f.ops.shared) / f.ops.tree : 0.0);
  }
}

// --out replaced as a whole: the folder is written beside it under a unique name and renamed
// into place, so a reader (or a build) never sees a mix of old and new files, files of an older
// generation never linger, and an error leaves the old folder as it was.
void write_folder_as_a_whole(const SolverCodegenResult& r, const std::string& out_arg) {
  namespace fs = std::filesystem;
  const fs::path out = fs::absolute(fs::path(out_arg)).lexically_normal();
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(out, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw std::runtime_error("--out: '" + out_arg + "' exists and is not a folder");
  const fs::path parent = out.parent_path();
  if (!fs::is_directory(parent, ec)) {
    throw std::runtime_error("--out: parent folder '" + parent.string() + "' does not exist");
  }
  const fs::path staging = jit::unique_temp_path(out);
  try {
    r.write(staging);
  } catch (...) {
    fs::remove_all(staging, ec);
    throw;
  }
  fs::path old;
  if (fs::exists(st)) {
    old = jit::unique_temp_path(out);
    fs::rename(out, old);
  }
  fs::rename(staging, out, ec);
  if (ec) {
    if (!old.empty()) fs::rename(old, out);
    fs::remove_all(staging);
    throw std::runtime_error("--out: cannot move the new folder into place: " + ec.message());
  }
  if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace

void print_codegen_table(const ModelCodegenResult& r, std::ostream& os) {
  os << fmt::format("{:<24} {:>8} {:>12} {:>16} {:>8}\n", "function", "nnz", "operations",
                    "without sharing", "ratio");
  print_function_rows(r.module, os);
  os << fmt::format("generation time: {:.3f} ms\n", r.seconds * 1e3);
}

void register_generate(CLI::App& app, CommandList& commands) {
  auto* sub = app.add_subcommand(
      "generate", "emit the C solver of an airframe (model, stage functions, SQP-RTI, QP)");
  auto out = std::make_shared<std::string>();
  auto json = std::make_shared<std::string>();
  auto airframe_file = std::make_shared<std::string>();
  sub->add_option("--airframe", *airframe_file,
                  "airframe file (YAML); default: the built-in paper platform");
  sub->add_option("--out", *out, "output folder")->required();
  sub->add_option("--json", *json, "write a machine-readable summary here");
  commands.emplace_back(sub, [out, json, airframe_file] {
    airframe::Airframe a = airframe_file->empty() ? airframe::Airframe::paper_default()
                                                  : airframe::load_airframe(*airframe_file);
    SolverCodegenResult r = generate_solver_code(a);
    write_folder_as_a_whole(r, *out);
    print_codegen_table(r.model, std::cout);
    print_function_rows(r.ocp, std::cout);
    std::cout << fmt::format("solver generation time: {:.3f} ms\n", r.seconds * 1e3);
    std::cout << fmt::format("wrote {}/ ({} files); compile {}\n", *out, r.files.size() + 6,
                             fmt::join(r.compile_units(), ", "));
    if (!json->empty()) {
      plot::write_file_atomically(*json, summary_json(r).dump(2) + "\n");
    }
    return 0;
  });
}

}  // namespace loong::cli
