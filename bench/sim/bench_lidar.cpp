// LiDAR and world timing (Release): median milliseconds per frame along a 100 m flight at
// 20 m/s with 10 Hz frames (50 frames, 5 s of flight), plus PCD load and distance queries.
// Prints medians of thread CPU time (robust on a shared, oversubscribed machine) and of wall
// time; under 100 ms per frame means the LiDAR simulates faster than real time.
//   build/rel/bench/sim/bench_sim_lidar [path/to/map.pcd]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/lidar.hpp"
#include "sim/pcd.hpp"
#include "sim/point_cloud_world.hpp"
#include "sim/procedural_worlds.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace loong::sim;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// CPU time of this thread in milliseconds.
double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

// 50 frames from `start` towards `start + 100 m * dir`, sensor yawed along the flight.
void fly(const char* name, const World& world, const Lidar& lidar, Eigen::Vector3d start,
         Eigen::Vector3d dir) {
  const double yaw = std::atan2(dir.y(), dir.x());
  const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  std::vector<double> ms, cpu;
  std::size_t points = 0;
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector3d p = start + (2.0 * k) * dir;  // 20 m/s * 0.1 s
    const auto t0 = Clock::now();
    const double c0 = cpu_ms();
    const LidarFrame f = lidar.scan(world, p, q, static_cast<std::uint64_t>(k));
    cpu.push_back(cpu_ms() - c0);
    ms.push_back(ms_since(t0));
    points += f.points.size();
  }
  double total = 0;
  for (double m : cpu) total += m;
  std::printf(
      "%-32s rays %5zu returns %5zu | CPU median %6.2f ms p90 %6.2f max %6.2f | wall median"
      " %6.2f ms | real-time factor (CPU) %.0fx\n",
      name, lidar.rays_per_frame(), points / 50, percentile(cpu, 0.5), percentile(cpu, 0.9),
      *std::max_element(cpu.begin(), cpu.end()), percentile(ms, 0.5), 5000.0 / total);
}

void distance_queries(const char* name, const World& world, Eigen::Vector3d start,
                      Eigen::Vector3d dir) {
  // Collision truth at 1 kHz along the same 100 m path: 5000 queries.
  std::vector<double> us;
  volatile double sink = 0;
  for (int rep = 0; rep < 5; ++rep) {
    const double c0 = cpu_ms();
    for (int k = 0; k < 5000; ++k) sink = sink + world.distance(start + (0.02 * k) * dir);
    us.push_back((cpu_ms() - c0) * 1000.0 / 5000.0);
  }
  std::printf("%-32s distance query CPU median %.2f us\n", name, percentile(us, 0.5));
}

}  // namespace

int main(int argc, char** argv) {
  const std::string map =
      argc > 1 ? std::string(argv[1]) : std::string(LOONG_SOURCE_DIR) + "/../shared/data/maps/super_random_map_24_6635.pcd";
  const Lidar mid360(LidarConfig{});
  LidarConfig uc;
  uc.pattern = LidarPattern::uniform360;
  const Lidar uniform(uc);

  if (std::filesystem::exists(map)) {
    std::vector<double> load_ms, load_cpu;
    std::vector<Eigen::Vector3d> pts;
    for (int rep = 0; rep < 5; ++rep) {
      const auto t0 = Clock::now();
      const double c0 = cpu_ms();
      pts = load_pcd(map);
      load_cpu.push_back(cpu_ms() - c0);
      load_ms.push_back(ms_since(t0));
    }
    std::printf("load_pcd %s: %zu points, CPU median %.1f ms, wall median %.1f ms\n", map.c_str(),
                pts.size(), percentile(load_cpu, 0.5), percentile(load_ms, 0.5));
    const double c0 = cpu_ms();
    const PointCloudWorld world(pts, 0.1);
    std::printf("PointCloudWorld build (0.1 m voxels, %zu occupied): CPU %.1f ms\n",
                world.occupied_count(), cpu_ms() - c0);
    // SUPER's mission: start (0, -50, 1.5) towards +y.
    fly("SUPER map, Mid-360", world, mid360, {0, -50, 1.5}, {0, 1, 0});
    fly("SUPER map, uniform 360 (40x500)", world, uniform, {0, -50, 1.5}, {0, 1, 0});
    distance_queries("SUPER map", world, {0, -50, 1.5}, {0, 1, 0});
  } else {
    std::printf("map %s not found: skipping the point-cloud benchmarks\n", map.c_str());
  }

  ForestParams fp;
  fp.seed = 1;
  fp.size_x = 120;
  fp.size_y = 40;
  const auto forest = make_forest_world(fp);
  std::printf("%s\n", forest->describe().c_str());
  fly("forest, Mid-360", *forest, mid360, {-50, 0, 1.5}, {1, 0, 0});
  fly("forest, uniform 360 (40x500)", *forest, uniform, {-50, 0, 1.5}, {1, 0, 0});
  distance_queries("forest", *forest, {-50, 0, 1.5}, {1, 0, 0});

  const auto tc = make_time_critical_world(1);
  std::printf("%s\n", tc->describe().c_str());
  fly("time-critical, Mid-360", *tc, mid360, {0, -50, 1.5}, {0, 1, 0});
  distance_queries("time-critical", *tc, {0, -50, 1.5}, {0, 1, 0});
  return 0;
}
