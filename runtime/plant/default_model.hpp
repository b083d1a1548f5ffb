#pragma once
// The checked-in generated model of the default airframe (generated/loong_default).
#include "plant/plant_model.hpp"

namespace loong::plant {

GeneratedModelFunctions defaultGeneratedModel();

}  // namespace loong::plant
