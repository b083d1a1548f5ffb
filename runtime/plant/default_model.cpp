#include "plant/default_model.hpp"

#include <algorithm>

#include "loong_default_model.h"

namespace loong::plant {

GeneratedModelFunctions defaultGeneratedModel() {
  GeneratedModelFunctions m;
  m.f = &loong_default_f;
  m.jac_x = &loong_default_jac_x;
  m.jac_x_sparsity = &loong_default_jac_x_sparsity_out;
  m.nx = LOONG_DEFAULT_F_IN0_SIZE;
  m.nu = LOONG_DEFAULT_F_IN1_SIZE;
  m.work_size = std::max(LOONG_DEFAULT_F_WORK_SIZE, LOONG_DEFAULT_JAC_X_WORK_SIZE);
  return m;
}

}  // namespace loong::plant
