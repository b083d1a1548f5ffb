#include "validation/generated_folder.hpp"

#include "solver/solver_codegen.hpp"

namespace loong::validation {

void generate_folder(const airframe::Airframe& af, const std::filesystem::path& dir) {
  generate_solver_code(af).write(dir);
}

CompiledCode compile_generated_folder(const std::filesystem::path& dir, const std::string& name,
                                      const std::filesystem::path& build_dir,
                                      const std::string& optimisation) {
  return CompiledCode::compile_folder(
      dir, build_dir, {name + "_model.c", name + "_ocp.c", name + "_solver.c"}, optimisation);
}

}  // namespace loong::validation
