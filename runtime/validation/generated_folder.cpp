#include "validation/generated_folder.hpp"

#include "model_codegen.hpp"
#include "ocp/quadrotor_mpcc.hpp"
#include "ocp/stage_functions.hpp"

namespace loong::validation {

void generate_folder(const airframe::Airframe& af, const std::filesystem::path& dir) {
  generate_model_code(af.params).module.write(dir);
  codegen::CModule stages(af.params.name + "_stages");
  ocp::emit_ocp_stage_functions(ocp::build_quadrotor_mpcc(af).problem, stages);
  stages.write(dir);
}

}  // namespace loong::validation
