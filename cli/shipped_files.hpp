#pragma once
// Data files the `loong` executable ships with (the default airframe, the time-allocation MLP).
// An installed executable finds them under <prefix>/share/loong/, a build-tree executable in the
// source tree, so `cmake --install` output keeps working after the source tree is gone.
#include <string>

namespace loong::cli {

// The default airframe file: airframes/default.yaml.
std::string default_airframe_path();

// The SUPER benchmark map of the demo mission (the shared data folder beside the source tree).
std::string super_map_path();

// The shipped time-allocation MLP weights: runtime/trajectory/weights/timealloc_mlp.bin.
std::string timealloc_weights_path();

}  // namespace loong::cli
