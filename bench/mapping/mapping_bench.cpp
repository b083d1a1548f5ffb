// Timings (thread CPU time) of the mapping front end on the paper's scales; prints median / p99 /
// max per stage.
//
//   loong_mapping_bench [path/to/map.pcd] [--repeats N]
//
// 1. insert: a 20k-point scan into the default 40 x 40 x 6 m, 0.1 m window (0.2 m inflation);
// 2. recenter: the window follows a vehicle flying at 20 m/s (0.2 m per 10 ms cycle);
// 3. box query: a 4 x 4 x 3 m box (a corridor seed's neighbourhood);
// 4. A* and shortening on a random cluttered 40 x 40 m window (pillars), start/goal >= 15 m apart;
// 5. the same on the SUPER benchmark map (if the PCD is readable): its start to a goal 40 m on.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "loong/mapping/astar_planner.hpp"
#include "loong/mapping/path_shortening.hpp"
#include "loong/mapping/sliding_voxel_map.hpp"

namespace {

using loong::mapping::AStarConfig;
using loong::mapping::AStarPlanner;
using loong::mapping::AStarResult;
using loong::mapping::LocalMapConfig;
using loong::mapping::PathShortener;
using loong::mapping::SearchStatus;
using loong::mapping::SlidingVoxelMap;
// Thread CPU time, not wall time: the build machine is shared and heavily loaded, and CPU time
// is what a dedicated flight computer core would spend.
struct Clock {
  using time_point = double;  // seconds
  static time_point now() {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  }
};
using Points = std::vector<Eigen::Vector3d>;

double microsSince(Clock::time_point t0) {
  return (Clock::now() - t0) * 1e6;
}

void report(const char* name, std::vector<double> t, const char* extra = "") {
  if (t.empty()) return;
  std::sort(t.begin(), t.end());
  const auto pick = [&](double q) {
    return t[std::min(t.size() - 1, static_cast<std::size_t>(q * (t.size() - 1) + 0.5))];
  };
  std::printf("%-44s n=%5zu  median %9.1f us  p99 %9.1f us  max %9.1f us  %s\n", name, t.size(),
              pick(0.5), pick(0.99), t.back(), extra);
}

// Tiny private reader for ASCII PCD files with x y z first (the real loader is runtime/sim's).
Points readAsciiPcd(const std::string& path) {
  Points pts;
  std::ifstream in(path);
  std::string line;
  bool data = false;
  while (std::getline(in, line)) {
    if (!data) {
      if (line.rfind("DATA", 0) == 0) {
        if (line.find("ascii") == std::string::npos) return {};
        data = true;
      }
      continue;
    }
    std::istringstream ss(line);
    Eigen::Vector3d p;
    if (ss >> p.x() >> p.y() >> p.z()) pts.push_back(p);
  }
  return pts;
}

// Surface points of random vertical pillars (radius 0.15..0.5 m, full height) in a square.
Points pillarField(std::mt19937& rng, int pillars, double half_extent, double z_lo, double z_hi) {
  std::uniform_real_distribution<double> u(-half_extent, half_extent), rad(0.15, 0.5);
  Points pts;
  for (int i = 0; i < pillars; ++i) {
    const double cx = u(rng), cy = u(rng), r = rad(rng);
    const int around = std::max(8, static_cast<int>(2.0 * M_PI * r / 0.08));
    for (double z = z_lo; z < z_hi; z += 0.08) {
      for (int k = 0; k < around; ++k) {
        const double a = 2.0 * M_PI * k / around;
        pts.emplace_back(cx + r * std::cos(a), cy + r * std::sin(a), z);
      }
    }
  }
  return pts;
}

// A LiDAR-like scan: `n` points drawn from the obstacle surface points within `range` of `c`.
Points scanFrom(const Points& world, const Eigen::Vector3d& c, double range, std::size_t n,
                std::mt19937& rng) {
  Points near;
  for (const auto& p : world) {
    if ((p - c).norm() < range) near.push_back(p);
  }
  Points scan;
  if (near.empty()) return scan;
  std::uniform_int_distribution<std::size_t> pick(0, near.size() - 1);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (std::size_t i = 0; i < n; ++i) {
    scan.push_back(near[pick(rng)] + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  }
  return scan;
}

struct PlanStats {
  std::vector<double> astar, shorten, total;
  int found = 0, exhausted = 0, other = 0;
  double expansions = 0.0;
  double grid_len = 0.0, short_len = 0.0;
};

void planOnce(const SlidingVoxelMap& map, AStarPlanner& planner, PathShortener& shortener,
              const Eigen::Vector3d& s, const Eigen::Vector3d& g, PlanStats& st) {
  const auto t0 = Clock::now();
  const AStarResult r = planner.search(s, g);
  const double ta = microsSince(t0);
  const auto t1 = Clock::now();
  const auto path = shortener.shorten(map, r.path);
  const double ts = microsSince(t1);
  st.astar.push_back(ta);
  st.shorten.push_back(ts);
  st.total.push_back(ta + ts);
  st.expansions += static_cast<double>(r.expansions);
  if (r.status == SearchStatus::kBudgetExhausted) ++st.exhausted;
  if (r.status == SearchStatus::kFound) {
    ++st.found;
    st.grid_len += r.length;
    st.short_len += loong::mapping::polylineLength(path);
  } else if (r.status != SearchStatus::kBudgetExhausted) {
    ++st.other;
  }
}

void reportPlan(const char* prefix, const PlanStats& st) {
  char extra[200];
  const int n = st.found + st.exhausted + st.other;
  std::snprintf(extra, sizeof extra,
                "found %d, budget-exhausted %d, other %d; mean expansions %.0f; "
                "shortened/grid length %.3f",
                st.found, st.exhausted, st.other, st.expansions / std::max(1, n),
                st.grid_len > 0 ? st.short_len / st.grid_len : 0.0);
  report((std::string(prefix) + " A*").c_str(), st.astar);
  report((std::string(prefix) + " shortening").c_str(), st.shorten);
  report((std::string(prefix) + " A* + shortening").c_str(), st.total, extra);
}

}  // namespace

int main(int argc, char** argv) {
  std::string pcd = LOONG_DEFAULT_PCD;
  int repeats = 200;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeats" && i + 1 < argc) {
      repeats = std::max(1, std::atoi(argv[++i]));
    } else {
      pcd = a;
    }
  }
  std::mt19937 rng(42);
  const LocalMapConfig cfg;  // 0.1 m, 40 x 40 x 6 m, 0.2 m inflation
  AStarConfig acfg;

  // --- random cluttered world --------------------------------------------------------------
  const Points world = pillarField(rng, 600, 20.0, 0.0, 6.0);
  std::printf("cluttered world: %zu surface points, 600 pillars in 40 x 40 m\n", world.size());
  SlidingVoxelMap map(cfg, Eigen::Vector3d(0.0, 0.0, 3.0));
  std::vector<Points> scans;
  for (int i = 0; i < 20; ++i) {
    scans.push_back(scanFrom(world, Eigen::Vector3d(0.0, 0.0, 3.0), 20.0, 20000, rng));
  }
  std::vector<double> t_insert;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = Clock::now();
    map.insert(scans[static_cast<std::size_t>(i) % scans.size()]);
    t_insert.push_back(microsSince(t0));
  }
  report("insert 20k-point scan", t_insert);
  map.insert(world);  // the whole field known, as after a few seconds of flight

  std::vector<double> t_box;
  Points box_out;
  box_out.reserve(200000);
  std::uniform_real_distribution<double> u(-15.0, 15.0);
  std::size_t box_points = 0;
  for (int i = 0; i < repeats; ++i) {
    const Eigen::Vector3d c(u(rng), u(rng), 3.0);
    const auto t0 = Clock::now();
    box_points +=
        map.queryBox(c - Eigen::Vector3d(2, 2, 1.5), c + Eigen::Vector3d(2, 2, 1.5), box_out);
    t_box.push_back(microsSince(t0));
  }
  char extra[96];
  std::snprintf(extra, sizeof extra, "mean %.0f points", double(box_points) / repeats);
  report("box query 4 x 4 x 3 m", t_box, extra);

  PathShortener shortener(acfg.node_budget);
  const int plan_repeats = std::max(1, repeats / 4);
  // (weight, node budget): exact A*, weighted A*, and the budget-bounded setting for 10 ms.
  const std::pair<double, std::size_t> settings[] = {
      {1.0, acfg.node_budget}, {1.5, acfg.node_budget}, {3.0, acfg.node_budget}, {1.5, 20000}};
  for (const auto& [w, budget] : settings) {
    AStarConfig wcfg = acfg;
    wcfg.heuristic_weight = w;
    wcfg.node_budget = budget;
    AStarPlanner planner(map, wcfg);
    PlanStats cluttered;
    std::mt19937 pair_rng(7);  // same start/goal pairs for every weight
    std::uniform_real_distribution<double> up(-15.0, 15.0);
    for (int i = 0; i < plan_repeats; ++i) {
      Eigen::Vector3d s, g;
      do {
        s = Eigen::Vector3d(up(pair_rng), up(pair_rng), 1.0 + 0.2 * std::abs(up(pair_rng)));
        g = Eigen::Vector3d(up(pair_rng), up(pair_rng), 1.0 + 0.2 * std::abs(up(pair_rng)));
      } while ((s - g).norm() < 15.0 || map.inflatedAt(s) || map.inflatedAt(g));
      planOnce(map, planner, shortener, s, g, cluttered);
    }
    const std::string name = "cluttered w=" + std::to_string(w).substr(0, 3) +
                             " budget=" + std::to_string(budget / 1000) + "k";
    reportPlan(name.c_str(), cluttered);
  }

  // Window following a vehicle at 20 m/s along x (0.2 m = 2 voxels per cycle), with a fresh
  // scan each cycle: the steady-state per-cycle map update.
  std::vector<double> t_recenter, t_cycle_insert;
  for (int i = 0; i < repeats; ++i) {
    const Eigen::Vector3d c(0.2 * i - 10.0, 0.0, 3.0);
    const auto t0 = Clock::now();
    map.recenter(c);
    t_recenter.push_back(microsSince(t0));
    const auto t1 = Clock::now();
    map.insert(scans[static_cast<std::size_t>(i) % scans.size()]);
    t_cycle_insert.push_back(microsSince(t1));
  }
  report("recenter by 0.2 m", t_recenter);
  report("insert 20k-point scan after move", t_cycle_insert);

  // --- SUPER benchmark map -----------------------------------------------------------------
  const Points super = readAsciiPcd(pcd);
  if (super.empty()) {
    std::printf("PCD map not read (%s): skipped\n", pcd.c_str());
    return 0;
  }
  std::printf("SUPER map: %zu points from %s\n", super.size(), pcd.c_str());
  PlanStats super_stats;
  std::vector<double> t_fill;
  std::uniform_real_distribution<double> ux(-5.0, 5.0), uy(-48.0, 10.0);
  for (int i = 0; i < std::max(1, repeats / 10); ++i) {
    const Eigen::Vector3d start(ux(rng), uy(rng), 1.5);
    SlidingVoxelMap local(cfg, start);
    const auto t0 = Clock::now();
    const auto st = local.insert(super);
    t_fill.push_back(microsSince(t0));
    if (i == 0) {
      std::printf("  window at (%.1f, %.1f): %zu points inside, %zu outside\n", start.x(),
                  start.y(), st.inserted, st.outside_window);
    }
    if (local.inflatedAt(start)) continue;
    AStarConfig scfg = acfg;
    scfg.heuristic_weight = 1.5;
    AStarPlanner p(local, scfg);
    for (int k = 0; k < 10; ++k) {
      // The mission goal 40 m ahead is beyond the window: A* projects it onto the window.
      planOnce(local, p, shortener, start, start + Eigen::Vector3d(ux(rng), 40.0, 0.0),
               super_stats);
    }
  }
  report("SUPER: insert whole map (187k)", t_fill);
  reportPlan("SUPER w=1.5", super_stats);
  return 0;
}
