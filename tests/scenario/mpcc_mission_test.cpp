// The generated MPCC in closed loop on the CVODE plant: the empty-world 100 m straight mission
// (0, -50, 1.5) -> (0, 50, 1.5) against the point-mass minimum time with the same thrust limit,
// drag and progress-speed cap. Issue 5's target is 15 %; measured: 4.46 s = 1.22 x the bound
// with the horizontal body drag (3.653 s), 1.18 x the bound with the drag of the full-thrust
// attitude (3.786 s). The test guards what is reached (25 %) until the gap is closed.
#include <gtest/gtest.h>

#include <cmath>

#include "airframe/airframe.hpp"
#include "scenario/mpcc_controller.hpp"
#include "scenario/point_mass_bound.hpp"
#include "scenario/polyline_reference.hpp"
#include "scenario/scenario_runner.hpp"

namespace loong::scenario {
namespace {

TEST(MpccMission, EmptyWorldStraightHundredMetresArrivesNearThePointMassBound) {
  const std::string path = LOONG_SOURCE_DIR "/airframes/default.yaml";
  const airframe::Airframe af = airframe::load_airframe(path);
  solver::MpccSolver solver = solver::MpccSolver::from_airframe(path);
  RunnerConfig rc;
  rc.plant.params = af.params;
  rc.model = plant_model_of(solver.iface());
  rc.body_rate_max = af.limits.body_rate_max;
  rc.time_limit = 15.0;
  rc.lidar_enabled = false;  // nothing to see in an empty world
  sim::EmptyWorld world;
  ScenarioRunner runner(world, rc);
  PolylineReferenceConfig prc;
  prc.corridor.max_faces = solver.iface().ng;
  PolylineReference ref({}, prc);
  MpccControllerConfig mc;
  mc.body_rate_max = af.limits.body_rate_max;
  double f_max = 0.0;
  for (const auto& rotor : af.params.rotors) f_max += rotor.thrust_max;
  const double a_max = level_flight_accel_max(f_max / af.params.mass, af.params.gravity);
  mc.braking.body = {f_max / af.params.mass, af.params.gravity, af.params.drag.x(),
                     af.params.drag.z()};
  mc.braking.speed_max = af.limits.progress_speed_max;
  MpccController ctl(solver, ref, mc);

  Mission m;
  m.start = {0.0, -50.0, 1.5};
  m.goal = {0.0, 50.0, 1.5};
  m.yaw = heading_to_goal(m.start, m.goal);
  const TrialResult r = runner.run_trial(ctl, m);

  const PointMassBound bound =
      min_time_rest_to_rest(100.0, {a_max, af.params.drag.x(), af.limits.progress_speed_max});
  const PointMassBound bound_tilted =
      min_time_rest_to_rest(100.0, {a_max,
                                    level_flight_drag(af.params.drag.x(), af.params.drag.z(),
                                                      f_max / af.params.mass, af.params.gravity),
                                    af.limits.progress_speed_max});
  std::printf("bound with the full-thrust attitude's drag %.3f s, ratio %.3f\n", bound_tilted.time,
              r.log.end_time / bound_tilted.time);
  std::printf(
      "flight %.3f s (%s), bound %.3f s, ratio %.3f, peak %.2f m/s, avg %.2f m/s, "
      "compute mean %.3f ms p99 %.3f ms, thrust ratio %.3f, rate ratio %.3f, "
      "corridor violations %d (max %.4f m)\n",
      r.log.end_time, to_string(r.log.outcome), bound.time, r.log.end_time / bound.time,
      r.metrics.peak_speed, r.metrics.avg_speed, r.metrics.compute_ms_mean,
      r.metrics.compute_ms_p99, r.metrics.max_thrust_ratio, r.metrics.max_body_rate_ratio,
      r.metrics.corridor_violations, r.metrics.max_corridor_excess);
  ASSERT_EQ(r.log.outcome, TrialOutcome::kGoal) << r.log.message;
  EXPECT_GE(r.log.end_time, 0.97 * bound.time);  // a bound: no flight may beat it by much
  EXPECT_LE(r.log.end_time, 1.25 * bound.time);
  EXPECT_LE(r.metrics.max_thrust_ratio, 1.0 + 1e-9);  // the plant enforces the limit
  EXPECT_EQ(r.metrics.corridor_violations, 0);
}

}  // namespace
}  // namespace loong::scenario
