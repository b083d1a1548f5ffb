#pragma once
// Emits the model functions (dynamics and Jacobians) of an airframe as one C module.
#include <filesystem>
#include <string>

#include "codegen/c_emitter.hpp"
#include "models/quadrotor.hpp"

namespace loong {

struct ModelCodegenResult {
  codegen::CModule module;
  double seconds = 0.0;  // time to build the model, differentiate and emit
};

// The module is named <params.name>_model; its functions <params.name>_f, _jac_x, _jac_u, _f_jac.
ModelCodegenResult generate_model_code(const models::QuadrotorParams& params);

}  // namespace loong
