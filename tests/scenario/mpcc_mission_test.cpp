// The generated MPCC in closed loop on the CVODE plant: the empty-world 100 m straight mission
// (0, -50, 1.5) -> (0, 50, 1.5) against the point-mass minimum time with the same thrust limit,
// drag and progress-speed cap (issue 5). Two yardsticks, both rest to rest in level
// flight: the closed form with the horizontal body drag along the path (3.653 s) and the
// thrust-vector point mass with the body's anisotropic drag (3.799 s, tighter; no flight of the
// line can beat it). Braking with the rotors' thrust turn: 4.28 s = 1.172 x 3.653 s = 1.126 x 3.799
// s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

#include "airframe/airframe.hpp"
#include "scenario/collective_floor.hpp"
#include "scenario/frontend_reference.hpp"
#include "scenario/level_flight_bound.hpp"
#include "scenario/mpcc_controller.hpp"
#include "scenario/point_mass_bound.hpp"
#include "scenario/polyline_reference.hpp"
#include "scenario/scenario_runner.hpp"
#include "sim/world_spec.hpp"

namespace loong::scenario {
namespace {

// The default airframe's MPCC with the terminal braking of `loong sim`, flown from rest at
// (0, -50, 1.5) to (0, 50, 1.5) in the empty world (no LiDAR: nothing to see) along `ref`.
struct Flight {
  TrialResult result;
  double bound = 0.0;       // s, closed-form point-mass bound (horizontal drag)
  double body_bound = 0.0;  // s, thrust-vector point mass with the body drag
};

Flight fly_mission(ReferenceSource& ref, solver::MpccSolver& solver, double time_limit,
                   double tilt_max = 4.0) {
  const airframe::Airframe af = airframe::load_airframe(LOONG_SOURCE_DIR "/airframes/default.yaml");
  RunnerConfig rc;
  rc.plant.params = af.params;
  rc.model = plant_model_of(solver.iface());
  rc.body_rate_max = af.limits.body_rate_max;
  rc.time_limit = time_limit;
  rc.lidar_enabled = false;
  sim::EmptyWorld world;
  ScenarioRunner runner(world, rc);
  MpccControllerConfig mc = mpcc_controller_config(af);
  mc.tilt_max = tilt_max;
  const double a_max = level_flight_accel_max(mc.braking.body.collective_max, af.params.gravity);
  MpccController ctl(solver, ref, mc);
  Mission m;
  m.start = {0.0, -50.0, 1.5};
  m.goal = {0.0, 50.0, 1.5};
  m.yaw = heading_to_goal(m.start, m.goal);
  Flight f;
  f.result = runner.run_trial(ctl, m);
  f.bound =
      min_time_rest_to_rest(100.0, {a_max, af.params.drag.x(), af.limits.progress_speed_max}).time;
  f.body_bound = min_time_level_flight(100.0, mc.braking.body, af.limits.progress_speed_max).time;
  return f;
}

double max_tilt_deg(const TrialLog& log) {
  double t = 0.0;
  for (const TrialSample& s : log.samples) t = std::max(t, s.tilt_deg);
  return t;
}

TEST(MpccMission, EmptyWorldStraightHundredMetresArrivesNearThePointMassBound) {
  const std::string path = LOONG_SOURCE_DIR "/airframes/default.yaml";
  solver::MpccSolver solver = solver::MpccSolver::from_airframe(path);
  PolylineReferenceConfig prc;
  prc.corridor.max_faces = solver.iface().ng;
  PolylineReference ref({}, prc);
  const Flight f = fly_mission(ref, solver, 15.0);
  const TrialResult& r = f.result;
  std::printf("bound with the body drag %.3f s, ratio %.3f\n", f.body_bound,
              r.log.end_time / f.body_bound);
  std::printf(
      "flight %.3f s (%s), bound %.3f s, ratio %.3f, peak %.2f m/s, avg %.2f m/s, "
      "compute mean %.3f ms p99 %.3f ms, thrust ratio %.3f, rate ratio %.3f, "
      "corridor violations %d (max %.4f m)\n",
      r.log.end_time, to_string(r.log.outcome), f.bound, r.log.end_time / f.bound,
      r.metrics.peak_speed, r.metrics.avg_speed, r.metrics.compute_ms_mean,
      r.metrics.compute_ms_p99, r.metrics.max_thrust_ratio, r.metrics.max_body_rate_ratio,
      r.metrics.corridor_violations, r.metrics.max_corridor_excess);
  ASSERT_EQ(r.log.outcome, TrialOutcome::kGoal) << r.log.message;
  // A lower bound: the arrival ball (1 m, 1 m/s) is worth less than 0.1 s of it.
  EXPECT_GE(r.log.end_time, f.body_bound - 0.1);
  // Within 15 % of the level-flight bound with the body drag (the tighter yardstick), and 20 %
  // of the point-mass one: the terminal braking plans the thrust turn the rotors can make
  // (attitude_agility.hpp), 0.66 s rather than the rate limit's 0.25 s, and starts braking earlier.
  EXPECT_LE(r.log.end_time, 1.15 * f.body_bound);
  EXPECT_LE(r.log.end_time, 1.20 * f.bound);
  EXPECT_LE(r.metrics.max_thrust_ratio, 1.0 + 1e-9);  // the plant enforces the limit
  EXPECT_EQ(r.metrics.corridor_violations, 0);
}

// The same mission through the planning front end (A*, corridors, re-planned every cycle from
// the sensed map: empty here), the reference `loong sim --reference frontend` flies: it must
// arrive within 15 % of the level-flight bound with the body drag (issue 13). Before the A*
// polyline became the MPCC's path the vehicle stopped 20 m in and limit-cycled for 27 s.
TEST(MpccMission, EmptyWorldFrontEndArrivesLikeTheStraightReference) {
  solver::MpccSolver solver =
      solver::MpccSolver::from_airframe(LOONG_SOURCE_DIR "/airframes/default.yaml");
  FrontEndReference ref(frontend_reference_config(solver.iface(), 0.2, 0.1, 90.0));
  const Flight f = fly_mission(ref, solver, 10.0);
  const TrialResult& r = f.result;
  std::printf("front end: %.3f s (%s), ratio %.3f, peak %.2f m/s, corridor violations %d\n",
              r.log.end_time, to_string(r.log.outcome), r.log.end_time / f.bound,
              r.metrics.peak_speed, r.metrics.corridor_violations);
  ASSERT_EQ(r.log.outcome, TrialOutcome::kGoal) << r.log.message;
  EXPECT_LE(r.log.end_time, 1.15 * f.body_bound);
  EXPECT_GT(r.metrics.peak_speed, 35.0);  // it flies the mission, it does not creep
  EXPECT_LE(r.metrics.max_corridor_excess, 0.2);
}

// The tilt bound (one soft row of the corridor stages, linearised at the warm start): the
// start of the 100 m mission tilts the vehicle ~75 deg to accelerate at the thrust limit; with
// a 40 deg bound the flown tilt stays at the bound.
TEST(MpccMission, TiltBoundHoldsTheFlownAttitude) {
  solver::MpccSolver solver =
      solver::MpccSolver::from_airframe(LOONG_SOURCE_DIR "/airframes/default.yaml");
  PolylineReferenceConfig prc;
  prc.corridor.max_faces = solver.iface().ng - 1;
  PolylineReference free_ref({}, prc), bound_ref({}, prc);
  const double tilt = 40.0 * std::numbers::pi / 180.0;
  const Flight free = fly_mission(free_ref, solver, 1.5);
  const Flight bound = fly_mission(bound_ref, solver, 1.5, tilt);
  const double free_tilt = max_tilt_deg(free.result.log);
  const double bound_tilt = max_tilt_deg(bound.result.log);
  std::printf("max tilt: free %.1f deg, bound 40 deg: %.1f deg\n", free_tilt, bound_tilt);
  EXPECT_GT(free_tilt, 60.0);
  // The rows hold every stage 1..N: the plan flies at the bound (40.0 deg measured). With the
  // rows on stages 1..G only the tail flipped (46-130 deg) and the flown tilt stayed at 29.6 deg.
  EXPECT_LT(bound_tilt, 41.0);
  EXPECT_GT(bound_tilt, 38.0);
}

}  // namespace
}  // namespace loong::scenario

namespace loong::scenario {
namespace {

// A short cluttered segment of the SUPER benchmark map, (0, 12, 1.5) -> (0, 45, 1.5), through
// the tangle of slanted poles at y 29-33 that the shortest A* path threads: the closed loop
// (front end on the sensed map, generic 360 deg LiDAR at 1 deg, CVODE plant) must arrive and
// keep the robot centre at least 0.3 m from every obstacle (robot radius 0.2 m). Release,
// measured: 2.57 s, min clearance 0.364 m with A*'s clearance preference; without it
// (frontend.path_clearance.penalty 0) 3.42 s and 0.258 m.
TEST(MpccMission, SuperMapPoleTangleIsFlownWithClearance) {
  const std::string airframe = LOONG_SOURCE_DIR "/airframes/default.yaml";
  const airframe::Airframe af = airframe::load_airframe(airframe);
  // With the collective floor, as `loong sim` flies it (controller.collective_floor).
  solver::MpccSolver solver = solver::MpccSolver::from_airframe(with_collective_floor(af));
  const std::unique_ptr<sim::World> world =
      sim::make_world("map:" LOONG_SOURCE_DIR "/../shared/data/maps/super_random_map_24_6635.pcd");
  RunnerConfig rc;
  rc.plant.params = af.params;
  rc.model = plant_model_of(solver.iface());
  rc.body_rate_max = af.limits.body_rate_max;
  rc.time_limit = 8.0;
  rc.lidar.pattern = sim::LidarPattern::uniform360;  // generic 360 at 1 deg (loong sim's default
  rc.lidar.elevation_min_deg = -89.0;                // is 0.3 deg: 10x the rays)
  rc.lidar.elevation_max_deg = 89.0;
  rc.lidar.rings = 179;
  rc.lidar.columns = 360;
  rc.lidar.min_range = 0.1;
  rc.lidar.max_range = 70.0;
  rc.lidar.downsample = 0.1;
  FrontEndReferenceConfig fc = frontend_reference_config(solver.iface(), 0.2, 0.1, 90.0);
  fc.limit_to_observed = true;
  fc.lidar = rc.lidar;
  fc.no_return_range = rc.lidar.max_range;
  FrontEndReference ref(fc);
  ScenarioRunner runner(*world, rc);
  MpccControllerConfig mc = mpcc_controller_config(af);  // as `loong sim` flies it
  mc.tilt_max = 85.0 * std::numbers::pi / 180.0;
  MpccController ctl(solver, ref, mc);
  Mission m;
  m.start = {0.0, 12.0, 1.5};
  m.goal = {0.0, 45.0, 1.5};
  m.yaw = heading_to_goal(m.start, m.goal);
  const TrialResult r = runner.run_trial(ctl, m);
  std::printf("pole tangle: %.3f s (%s), min clearance %.3f m, peak %.2f m/s\n", r.log.end_time,
              to_string(r.log.outcome), r.metrics.min_clearance, r.metrics.peak_speed);
  ASSERT_EQ(r.log.outcome, TrialOutcome::kGoal) << r.log.message;
  EXPECT_GE(r.metrics.min_clearance, 0.3);
  EXPECT_GT(r.metrics.peak_speed, 15.0);  // through the clutter at speed, not creeping
}

}  // namespace
}  // namespace loong::scenario
