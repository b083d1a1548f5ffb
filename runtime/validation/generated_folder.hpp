#pragma once
// The code under test: what `loong generate` writes for an airframe, and the functions of it
// that validation calls, looked up by the airframe's name.
#include <filesystem>

#include "airframe/airframe.hpp"
#include "validation/compiled_code.hpp"

namespace loong::validation {

// Generates the airframe's solver folder into dir, exactly as `loong generate` does.
void generate_folder(const airframe::Airframe& airframe, const std::filesystem::path& dir);

// Compiles a generated folder's units (<name>_model.c, <name>_ocp.c, <name>_solver.c) into
// build_dir with the strict C99 flags at `optimisation` and loads them.
CompiledCode compile_generated_folder(const std::filesystem::path& dir, const std::string& name,
                                      const std::filesystem::path& build_dir,
                                      const std::string& optimisation = "-O2");

}  // namespace loong::validation
