#include "frontend/mission_bench.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "frontend/front_end.hpp"
#include "loong/mapping/sliding_voxel_map.hpp"

namespace loong::frontend {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5));
  return v[i];
}

namespace {

// One pass along the mission on a fresh map and front end; appends to `out` when collecting.
void fly_pass(const std::vector<Eigen::Vector3d>& cloud, const MissionBenchOptions& o,
              MissionBenchTimes& out) {
  mapping::LocalMapConfig mcfg;
  mcfg.inflation_radius = o.inflation_radius;
  mapping::SlidingVoxelMap map(mcfg, o.start);
  FrontEnd fe(map, o.config);

  const double length = (o.goal - o.start).norm();
  const Eigen::Vector3d dir = (o.goal - o.start) / std::max(length, 1e-9);
  std::optional<Eigen::Vector3d> p_G;
  for (double s = 0.0; s <= length - o.step; s += o.step) {
    const Eigen::Vector3d p = o.start + s * dir;
    map.recenter(p);
    map.insert(cloud);  // points outside the window are counted and skipped
    FrontEndInput in;
    in.position = p;
    in.goal = o.goal;
    in.previous_p_G = p_G;
    const FrontEndResult r = fe.cycle(in);
    ++out.cycles;
    if (r.status == FrontEndStatus::kOk && !r.plan->braking) {
      ++out.planned_ok;
      out.segments += r.plan->num_segments;
      out.reused_corridors += r.plan->reused_corridors;
      if (r.allocation == AllocationSource::kMlp) ++out.mlp_allocations;
      // Reuse only a p_G ahead of the next position (the walk does not follow the plan).
      p_G =
          (r.plan->p_G - o.start).dot(dir) > s + o.step ? std::optional(r.plan->p_G) : std::nullopt;
    } else {
      p_G.reset();
    }
    const FrontEndTimings& t = r.timings;
    out.astar.push_back(t.astar_ms + t.shorten_ms);
    out.corridors.push_back(t.corridors_ms);
    out.waypoints.push_back(t.waypoints_ms);
    out.minco_alloc.push_back(t.allocation_ms + t.minco_ms);
    out.reference.push_back(t.reference_ms);
    out.total.push_back(t.total_ms);
  }
}

}  // namespace

MissionBenchTimes run_mission_bench(const std::vector<Eigen::Vector3d>& cloud,
                                    const MissionBenchOptions& o) {
  if (!(o.step > 0.0) || !std::isfinite(o.step))
    throw std::invalid_argument("mission bench: step must be finite and positive");
  if (!o.start.allFinite() || !o.goal.allFinite())
    throw std::invalid_argument("mission bench: start and goal must be finite");
  if (o.passes < 1) throw std::invalid_argument("mission bench: passes must be at least 1");
  if (o.warmup_passes < 0)
    throw std::invalid_argument("mission bench: warmup_passes must be non-negative");
  validate(o.config);  // before the warm-up, so a bad config fails at once
  for (int i = 0; i < o.warmup_passes; ++i) {
    MissionBenchTimes discarded;
    fly_pass(cloud, o, discarded);
  }
  MissionBenchTimes out;
  for (int i = 0; i < o.passes; ++i) fly_pass(cloud, o, out);
  out.passes = o.passes;
  return out;
}

}  // namespace loong::frontend
