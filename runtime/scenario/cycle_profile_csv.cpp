#include "scenario/cycle_profile_csv.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <numeric>

namespace loong::scenario {

std::string cycle_profile_csv(const CampaignResult& campaign) {
  std::string out = "trial,cycle,time,speed,compute_ms,frame";
  for (const char* name : frontend::kCyclePhaseNames) out += fmt::format(",{}", name);
  out += ",other,qp_iterations,astar_expansions,rays_traced,corridors_built";
  // The flight beside the compute: where a slow or failing cycle happened, and how close it was.
  out += ",x,y,z,tilt_deg,collective,clearance,corridor_excess,fallback";
  out += ",remaining,braking,mapping_ms\n";
  for (std::size_t t = 0; t < campaign.trials.size(); ++t) {
    const std::vector<TrialSample>& samples = campaign.trials[t].log.samples;
    for (std::size_t k = 1; k < samples.size(); ++k) {  // sample 0 has no cycle
      const TrialSample& s = samples[k];
      const frontend::CycleProfile& p = s.profile;
      out += fmt::format("{},{},{:.3f},{:.2f},{:.4f},{:d}", t, k - 1, s.time, s.velocity.norm(),
                         s.compute_ms, s.lidar_frame ? 1 : 0);
      for (double v : p.ms) out += fmt::format(",{:.4f}", v);
      const double phases = std::accumulate(p.ms.begin(), p.ms.end(), 0.0);
      out += fmt::format(",{:.4f},{},{},{},{}", std::max(0.0, s.compute_ms - phases),
                         p.qp_iterations, p.astar_expansions, p.rays_traced, p.corridors_built);
      out += fmt::format(",{:.3f},{:.3f},{:.3f},{:.1f},{:.2f},{:.3f},{:.3f},{:d}", s.position.x(),
                         s.position.y(), s.position.z(), s.tilt_deg, s.collective,
                         std::min(s.clearance, 99.0), s.corridor_excess, s.fallback ? 1 : 0);
      out += fmt::format(",{:.2f},{:d},{:.4f}\n", std::min(s.remaining, 999.0), s.braking ? 1 : 0,
                         s.mapping_ms);
    }
  }
  return out;
}

}  // namespace loong::scenario
