#pragma once
// The code under test: what `loong generate` writes for an airframe, and the functions of it
// that validation calls, looked up by the airframe's name.
#include <filesystem>

#include "airframe/airframe.hpp"
#include "validation/compiled_code.hpp"

namespace loong::validation {

// Generates the airframe's code into dir, exactly as `loong generate` does.
void generate_folder(const airframe::Airframe& airframe, const std::filesystem::path& dir);

}  // namespace loong::validation
