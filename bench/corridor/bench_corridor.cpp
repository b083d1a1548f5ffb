// Times CIRI corridor generation for seeds along SUPER's benchmark mission (0,-50,1.5) ->
// (0,50,1.5), robot radius 0.2 m, on a local crop (seed bounding box +- margin) of the map, and
// prints the median and p99 per corridor plus per-stage sizes. Wall time and this thread's CPU
// time are both reported: on a shared machine the CPU time is the figure that excludes waiting
// for a core.
//   bench_corridor [map.pcd] [margin_m=5] [repeats=50]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "corridor/ciri.hpp"
#include "corridor/mission_seeds.hpp"
#include "corridor/point_crop.hpp"
#include "sim/pcd.hpp"

using namespace loong::corridor;

namespace {
double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5));
  return v[i];
}
double thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}
}  // namespace

int main(int argc, char** argv) {
  const std::string map =
      argc > 1 && argv[1][0] != '\0'
          ? argv[1]
          : std::string(LOONG_SOURCE_DIR) + "/../shared/data/maps/super_random_map_24_6635.pcd";
  const double margin = argc > 2 ? std::atof(argv[2]) : 5.0;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 50;
  std::vector<Eigen::Vector3d> cloud;
  try {
    cloud = loong::sim::load_pcd(map);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_corridor: %s\n", e.what());
    return 1;
  }
  const double r = 0.2;
  MissionSeedOptions so;
  so.min_clearance = r + 0.1;
  const std::vector<Seed> seeds =
      mission_seeds(cloud, Eigen::Vector3d(0, -50, 1.5), Eigen::Vector3d(0, 50, 1.5), so);

  CorridorOptions opt;
  opt.robot_radius = r;
  CorridorBuilder builder;
  Corridor c;
  std::vector<Eigen::Vector3d> local;
  std::vector<double> times_us, cpu_us, crop_us;
  double faces = 0, mpcc_faces = 0, rounds = 0, newton = 0, points = 0, volume = 0;
  int failures = 0;
  for (const Seed& s : seeds) {
    const Eigen::Vector3d lo = s.a.cwiseMin(s.b).array() - margin;
    const Eigen::Vector3d hi = s.a.cwiseMax(s.b).array() + margin;
    for (int k = 0; k < repeats; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      crop_points(cloud, lo, hi, local);
      const auto t1 = std::chrono::steady_clock::now();
      const double c1 = thread_cpu_us();
      const CorridorStatus st = builder.build(s.a, s.b, local, lo, hi, opt, c);
      const double c2 = thread_cpu_us();
      const auto t2 = std::chrono::steady_clock::now();
      cpu_us.push_back(c2 - c1);
      times_us.push_back(std::chrono::duration<double, std::micro>(t2 - t1).count());
      crop_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      if (k == 0) {
        if (!usable(st)) ++failures;
        faces += c.full.size();
        mpcc_faces += c.mpcc.size();
        rounds += c.rounds;
        newton += c.mvie_newton_steps;
        volume += c.ellipsoid.volume();
        points += static_cast<double>(local.size());
      }
    }
  }
  const double n = static_cast<double>(seeds.size());
  std::printf("map %s: %zu points, %zu seeds, margin %.1f m, %d repeats\n", map.c_str(),
              cloud.size(), seeds.size(), margin, repeats);
  std::printf(
      "corridor build wall: median %.1f us, p99 %.1f us; thread CPU: median %.1f us, "
      "p99 %.1f us\n",
      percentile(times_us, 0.5), percentile(times_us, 0.99), percentile(cpu_us, 0.5),
      percentile(cpu_us, 0.99));
  std::printf("(crop of the full map, not counted: median %.1f us)\n", percentile(crop_us, 0.5));
  std::printf(
      "per corridor: %.0f points in crop, %.1f faces (%.1f for MPCC), %.2f rounds, "
      "%.1f MVIE Newton steps, inscribed ellipsoid %.2f m^3; failures %d\n",
      points / n, faces / n, mpcc_faces / n, rounds / n, newton / n, volume / n, failures);
  return failures == 0 ? 0 : 2;
}
