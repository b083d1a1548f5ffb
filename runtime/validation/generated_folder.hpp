#pragma once
// The code under test: what `loong generate` writes for an airframe, and the functions of it
// that validation calls, looked up by the airframe's name.
#include <filesystem>

#include "airframe/airframe.hpp"
#include "validation/compiled_code.hpp"

namespace loong::validation {

// Generates the airframe's solver folder into dir, exactly as `loong generate` does.
void generate_folder(const airframe::Airframe& airframe, const std::filesystem::path& dir);

// A folder given by the user (`loong validate --generated DIR`) is trusted in nothing before
// the first call into its code: against `expected_dir` (the folder generated fresh from the
// airframe), every file of it must be a regular file (not a link) of at most 64 MiB; the JSON
// metadata of <name>_model.json and <name>_ocp.json must list the same functions with the same
// inputs, output shapes, sparsity patterns and work sizes; every #define of <name>_config.h,
// <name>_model.h, <name>_ocp.h and <name>_solver.h (dimensions, layout, work sizes, bounds,
// weights, mass) must be equal. Only the C sources may differ: that is what validation
// measures. Throws std::runtime_error naming the folder, the file, the item, the folder's value
// and the airframe's: a folder generated from another airframe of the same name fails here.
void check_generated_folder(const std::filesystem::path& dir,
                            const std::filesystem::path& expected_dir, const std::string& name);

// After loading: every function of the expected metadata and <name>_interface are exported.
void check_generated_symbols(const CompiledCode& code, const std::filesystem::path& dir,
                             const std::filesystem::path& expected_dir, const std::string& name);

// Compiles a generated folder's units (<name>_model.c, <name>_ocp.c, <name>_solver.c) into
// build_dir with the strict C99 flags at `optimisation` and loads them.
CompiledCode compile_generated_folder(const std::filesystem::path& dir, const std::string& name,
                                      const std::filesystem::path& build_dir,
                                      const std::string& optimisation = "-O2");

}  // namespace loong::validation
