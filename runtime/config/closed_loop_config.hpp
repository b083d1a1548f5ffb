#pragma once
// The runtime configuration turned into the configurations of the modules it tunes. `loong sim`
// and `loong plan` both build their front end through frontend_config(), so that what `plan`
// shows is what `sim` flies (same corridor radius, map inflation, window, time allocation).
#include <string>

#include "airframe/airframe.hpp"
#include "config/runtime_config.hpp"
#include "loong_solver_interface.h"
#include "scenario/frontend_reference.hpp"
#include "sim/lidar.hpp"

namespace loong::config {

// What the front end takes from the MPCC it feeds: the horizon and stage length of its reference
// samples, the last corridor stage G and the soft rows per stage.
struct SolverShape {
  int horizon = 0;
  double dt = 0.0;
  int corridor_last = 0;
  int rows = 0;
  bool operator==(const SolverShape&) const = default;
};

// The shape of a built solver (`loong sim`), and the one the generator gives an airframe's
// solver (`loong plan`, which needs no compiled solver): horizon N, dt, G, corridor_rows.
SolverShape shape_of(const loong_solver_interface& solver);
SolverShape shape_of(const airframe::Airframe& airframe);

// The simulated LiDAR of a sensor setting. generic360 is the sensor of the paper's simulations
// (SUPER's simulator, high_speed.yaml: 360 deg x 178 deg, resolution_deg, 70 m range, 0.1 m blind
// zone, frames downsampled at 0.1 m); mid360 the real vehicle's Livox; off gives the mid360
// pattern (the caller does not cast it). Throws std::invalid_argument for a generic360
// resolution outside [0.1, 10] deg.
sim::LidarConfig lidar_config(const SensorSettings& sensor);

// The front-end reference as `loong sim` flies it (scenario::frontend_reference_config with the
// runtime config's robot radius, clearance margin and window), with the flight band, the
// allocation limits, the time allocation (mlp: the network in `mlp_weights`) and the
// observed-space limit on the configured LiDAR (off when the LiDAR is).
scenario::FrontEndReferenceConfig frontend_config(const RuntimeConfig& config,
                                                  const SolverShape& solver,
                                                  const std::string& mlp_weights);

// The map window of the front end is scenario::frontend_map_window (frontend_reference.hpp);
// `loong plan` maps the cloud through it centred here (the vehicle's x, y at the band's middle
// height), so that A* sees the band `loong sim` flies in.
Eigen::Vector3d frontend_map_centre(const scenario::FrontEndReferenceConfig& config,
                                    const Eigen::Vector3d& vehicle);

}  // namespace loong::config
