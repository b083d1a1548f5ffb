#include "frontend/front_end_plan.hpp"

namespace loong::frontend {

namespace {
// Reserves face capacity so that corridor builds into these objects do not allocate in cycle().
void reserve_faces(corridor::Corridor& c) {
  constexpr std::size_t kFaces = 256;
  c.full.faces.reserve(kFaces);
  c.mpcc.faces.reserve(kFaces);
}
}  // namespace

FrontEndPlan::FrontEndPlan(int max_segments, int horizon_N, std::size_t path_capacity)
    : corridors(static_cast<std::size_t>(max_segments)),
      corridor_boxes(static_cast<std::size_t>(max_segments)),
      corridor_stamps(static_cast<std::size_t>(max_segments), 0),
      waypoints(3, max_segments + 1),
      durations(max_segments),
      trajectory(max_segments),
      arc_length(max_segments),
      stages(static_cast<std::size_t>(horizon_N) + 1) {
  astar_path.reserve(path_capacity);
  path.reserve(static_cast<std::size_t>(max_segments) + 2);
  waypoints.setZero();
  durations.setZero();
  for (corridor::Corridor& c : corridors) reserve_faces(c);
  reserve_faces(local_corridor);
}

}  // namespace loong::frontend
