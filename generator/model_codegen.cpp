#include "model_codegen.hpp"

#include <chrono>

namespace loong {

ModelCodegenResult generate_model_code(const models::QuadrotorParams& params) {
  auto t0 = std::chrono::steady_clock::now();
  models::QuadrotorModel model = models::build_quadrotor(params);
  ModelCodegenResult r{codegen::CModule(params.name + "_model"), 0.0};
  for (const auto& f : models::model_functions(model, params.name)) r.module.add(f);
  (void)r.module.source();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace loong
