// `loong generate`: emit the C code of an airframe's model (and, later, its solver).
#include <fmt/format.h>

#include <fstream>
#include <iostream>

#include "airframe/airframe.hpp"
#include "commands.hpp"
#include "model_codegen.hpp"

namespace loong::cli {

namespace {

nlohmann::json summary_json(const ModelCodegenResult& r) {
  nlohmann::json j = r.module.metadata();
  j["generation_seconds"] = r.seconds;
  return j;
}

}  // namespace

void print_codegen_table(const ModelCodegenResult& r, std::ostream& os) {
  os << fmt::format("{:<24} {:>8} {:>12} {:>16} {:>8}\n", "function", "nnz", "operations",
                    "without sharing", "ratio");
  for (const auto& f : r.module.functions()) {
    int nnz = 0;
    for (const auto& s : f.output_sparsity) nnz += s.nnz();
    os << fmt::format("{:<24} {:>8} {:>12} {:>16.0f} {:>8.3f}\n", f.name, nnz, f.ops.shared,
                      f.ops.tree,
                      f.ops.tree > 0 ? static_cast<double>(f.ops.shared) / f.ops.tree : 0.0);
  }
  os << fmt::format("generation time: {:.3f} ms\n", r.seconds * 1e3);
}

void register_generate(CLI::App& app, CommandList& commands) {
  auto* sub =
      app.add_subcommand("generate", "emit the C code of an airframe's model and derivatives");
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
    ModelCodegenResult r = generate_model_code(a.params);
    r.module.write(*out);
    print_codegen_table(r, std::cout);
    std::cout << fmt::format(
        "wrote {}/{{{}.c, .h, .json}}\n", *out,
        r.module.functions().empty() ? "" : r.module.metadata()["module"].get<std::string>());
    if (!json->empty()) {
      std::ofstream(*json) << summary_json(r).dump(2) << "\n";
    }
    return 0;
  });
}

}  // namespace loong::cli
