#pragma once
// The whole generated solver of an airframe: model functions, OCP stage functions, a config
// header with every dimension, bound, weight and sparsity pattern as compile-time constants, and
// the verbatim QP / SQP-RTI templates. Written as one self-contained folder:
//
//   <name>_model.{c,h,json}   continuous dynamics and Jacobians (simulators, validation)
//   <name>_ocp.{c,h,json}     <name>_stage / <name>_terminal: the linearisation of one stage
//   <name>_config.h           LQP_* / LRTI_* macros of this airframe
//   <name>_solver.{h,c}       the embedder's header and the one file that instantiates the
//                             QP and SQP templates for this airframe
//   ocp_qp.{h,c}, sqp_rti.{h,c}, loong_solver_interface.h   templates (never compiled alone)
//   README.md                 what to compile
//
// Compile units: <name>_model.c, <name>_ocp.c, <name>_solver.c (C99, -lm).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "airframe/airframe.hpp"
#include "codegen/c_emitter.hpp"
#include "model_codegen.hpp"

namespace loong {

struct SolverCodegenResult {
  std::string name;
  ModelCodegenResult model;
  codegen::CModule ocp;
  std::vector<std::pair<std::string, std::string>> files;  // config, solver, templates, README
  double seconds = 0.0;                                    // everything, including the model

  // Every file into dir (created if missing); each written atomically.
  void write(const std::filesystem::path& dir) const;
  // The compile units, relative to the folder.
  std::vector<std::string> compile_units() const;
};

SolverCodegenResult generate_solver_code(const airframe::Airframe& airframe);

}  // namespace loong
