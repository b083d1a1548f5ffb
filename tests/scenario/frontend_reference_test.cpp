// The front-end reference glue of the MPCC: the flight band (virtual ground and ceiling) on the
// corridor handed to the solver, and the observed-space limit of the usable path. Both were
// collision causes on the SUPER map: the Mid-360 barely sees the ground under the vehicle, so
// the corridor box reached below the ground; and the front end treats unsensed space as free,
// so the vehicle flew at 31 m/s into a pillar no ray had seen.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "scenario/frontend_reference.hpp"
#include "scenario/observed_space.hpp"
#include "sim/cylinder_world.hpp"
#include "sim/lidar.hpp"
#include "sim/world.hpp"

namespace loong::scenario {
namespace {

TEST(ObservedSpace, MarksCellsAlongRaysUpToTheKeepOut) {
  ObservedSpace o;
  o.reset(Eigen::Vector3d(-5, -5, 0), Eigen::Vector3d(15, 5, 4), 0.4);
  const std::vector<Eigen::Vector3d> hit{Eigen::Vector3d(10.0, 0.1, 1.1)};
  o.add_rays(Eigen::Vector3d(0.1, 0.1, 1.1), hit, 1, 0.8);
  EXPECT_TRUE(o.observed(Eigen::Vector3d(0.1, 0.1, 1.1)));
  EXPECT_TRUE(o.observed(Eigen::Vector3d(5.0, 0.1, 1.1)));
  EXPECT_TRUE(o.observed(Eigen::Vector3d(8.9, 0.1, 1.1)));
  EXPECT_FALSE(o.observed(Eigen::Vector3d(9.9, 0.1, 1.1)));   // within the keep-out of the return
  EXPECT_FALSE(o.observed(Eigen::Vector3d(11.0, 0.1, 1.1)));  // behind the return
  EXPECT_FALSE(o.observed(Eigen::Vector3d(5.0, 1.5, 1.1)));   // beside the ray
  o.add_segment(Eigen::Vector3d(0.1, 0.1, 1.1), Eigen::Vector3d(0.1, 4.0, 1.1));
  EXPECT_TRUE(o.observed(Eigen::Vector3d(0.1, 3.9, 1.1)));
  EXPECT_FALSE(o.observed(Eigen::Vector3d(0.1, 0.1, 20.0)));  // outside the grid
  EXPECT_THROW(o.reset(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), 0.0),
               std::invalid_argument);
}

// Exact traversal against brute force: on random segments (inside, leaving, crossing and missing
// the grid; some axis-parallel, some through cell corners) every cell that a dense sampling of
// the segment (1e-3 cells apart) lands in, clear of its faces, is marked, and every marked cell's
// box touches the segment (slab test): the marked set is the set of cells the segment crosses.
TEST(ObservedSpace, MarksExactlyTheCellsASegmentCrosses) {
  const Eigen::Vector3d lo(-3.0, -2.0, 0.8), hi(3.0, 4.0, 2.8);
  const double cell = 0.4;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5.0, 6.0);
  std::uniform_int_distribution<int> grid(-10, 20);
  using Cell = std::tuple<int, int, int>;
  const auto cell_of = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d c = ((p - lo) / cell).array().floor();
    return Cell{int(c.x()), int(c.y()), int(c.z())};
  };
  const int nx = 15, ny = 15, nz = 5;
  int crossing = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Eigen::Vector3d a(u(rng), u(rng), 1.8 + 0.4 * u(rng)), b(u(rng), u(rng), 1.8 + 0.4 * u(rng));
    if (trial % 5 == 1) b = a + Eigen::Vector3d(u(rng), 0, 0);  // axis-parallel
    if (trial % 5 == 2) {                                       // through grid corners
      a = lo + cell * Eigen::Vector3d(grid(rng), grid(rng), grid(rng) % 6);
      b = lo + cell * Eigen::Vector3d(grid(rng), grid(rng), grid(rng) % 6);
    }
    ObservedSpace o;
    o.reset(lo, hi, cell);
    o.add_segment(a, b);
    std::set<Cell> sampled;
    const int samples = int((b - a).norm() / (1e-3 * cell)) + 1;
    for (int s = 0; s <= samples; ++s) {
      const Eigen::Vector3d p = a + (b - a) * (double(s) / samples);
      // Only points clear of every cell face: a segment lying in a face (the corner trials)
      // touches the cells on both sides and crosses neither; either may be marked.
      const Eigen::Vector3d g = (p - lo) / cell;
      if (((g.array() - g.array().round()).abs() < 1e-6).any()) continue;
      const Cell c = cell_of(p);
      const auto [x, y, z] = c;
      if (x >= 0 && x < nx && y >= 0 && y < ny && z >= 0 && z < nz) sampled.insert(c);
    }
    std::size_t marked = 0;
    for (int x = 0; x < nx; ++x)
      for (int y = 0; y < ny; ++y)
        for (int z = 0; z < nz; ++z) {
          const Eigen::Vector3d c_lo = lo + cell * Eigen::Vector3d(x, y, z);
          const bool m = o.observed(c_lo + Eigen::Vector3d::Constant(0.5 * cell));
          if (sampled.count({x, y, z}) != 0) {
            EXPECT_TRUE(m) << "trial " << trial << ": sampled cell " << x << " " << y << " " << z
                           << " not marked";
          }
          if (!m) continue;
          ++marked;
          // Slab test of the segment against the cell's box, grown by 1e-9 cells.
          double t0 = 0.0, t1 = 1.0;
          for (int k = 0; k < 3; ++k) {
            const double e = 1e-9 * cell, da = b[k] - a[k];
            const double bl = c_lo[k] - e, bh = c_lo[k] + cell + e;
            if (da == 0.0) {
              if (a[k] < bl || a[k] > bh) t1 = -1.0;
              continue;
            }
            double ta = (bl - a[k]) / da, tb = (bh - a[k]) / da;
            if (ta > tb) std::swap(ta, tb);
            t0 = std::max(t0, ta);
            t1 = std::min(t1, tb);
          }
          EXPECT_LE(t0, t1) << "trial " << trial << ": marked cell " << x << " " << y << " " << z
                            << " is not on the segment";
        }
    EXPECT_EQ(o.marked(), marked);
    crossing += marked > 0;
  }
  EXPECT_GT(crossing, 150);  // most segments cross the grid: the checks are not vacuous
}

FrontEndReferenceConfig config(bool observed) {
  FrontEndReferenceConfig c;
  c.front_end.horizon_N = 20;
  c.front_end.stage_dt = 0.03;
  c.front_end.corridor_G = 10;
  c.front_end.corridor.max_faces = 16;
  c.front_end.corridor.robot_radius = 0.2;
  c.front_end.allocation.max_speed = 20.0;
  c.front_end.allocation.max_acceleration = 15.0;
  c.map.inflation_radius = 0.2 + c.map.resolution * std::sqrt(3.0);
  c.limit_to_observed = observed;
  if (observed) c.lidar = sim::LidarConfig{};
  c.observed_spread_cycles = 0;  // one cycle traces its frame (the spread: its own test)
  // These tests check the frame handled inside its own cycle and the traced ray subset; the
  // defaults (the mapping thread, path visibility) have their own tests below.
  c.mapping_thread = false;
  c.path_visibility = false;
  return c;
}

Eigen::VectorXd hover_at(const Eigen::Vector3d& p) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(19);
  x.segment<3>(0) = p;
  x[3] = 1.0;
  return x;
}

// One cycle of the reference at p with the LiDAR frame `world` gives there (the empty world: no
// returns at all).
void one_cycle(FrontEndReference& ref, const Eigen::Vector3d& p, const Eigen::Vector3d& goal,
               const sim::World& world = sim::EmptyWorld()) {
  Mission m;
  m.start = p;
  m.goal = goal;
  const Eigen::VectorXd x = hover_at(p);
  ref.reset(m, x);
  const sim::Lidar lidar{sim::LidarConfig{}};
  const sim::LidarFrame frame = lidar.scan(world, p, Eigen::Quaterniond::Identity(), 0);
  const SensedCloud sensed;
  ControllerInput in;
  in.state = &x;
  in.sensed = &sensed;
  in.frame = &frame;
  ASSERT_TRUE(ref.update(in, 0.0, p));
  ASSERT_GT(ref.corridor().size(), 0);
}

// A reference reset at p (hovering, mission to goal) and the input of a cycle there carrying
// LiDAR frame 0 of `world`; clear in.frame for the cycles after it.
struct FrameCycle {
  FrameCycle(FrontEndReference& ref, const Eigen::Vector3d& p, const Eigen::Vector3d& goal,
             const sim::World& world)
      : x(hover_at(p)),
        frame(sim::Lidar{sim::LidarConfig{}}.scan(world, p, Eigen::Quaterniond::Identity(), 0)) {
    Mission m;
    m.start = p;
    m.goal = goal;
    ref.reset(m, x);
    in.state = &x;
    in.sensed = &sensed;
    in.frame = &frame;
  }
  FrameCycle(const FrameCycle&) = delete;
  FrameCycle& operator=(const FrameCycle&) = delete;
  Eigen::VectorXd x;
  sim::LidarFrame frame;
  SensedCloud sensed;
  ControllerInput in;
};

TEST(FrontEndReference, CorridorRowsKeepTheRobotInsideTheFlightBand) {
  FrontEndReferenceConfig c = config(false);
  FrontEndReference ref(c);
  const double floor = c.z_min - c.band_margin, ceiling = c.z_max + c.band_margin;
  // Seed at 1.5 m: the front end's own box reaches 1 m down (0.5 m), below the band's floor.
  one_cycle(ref, Eigen::Vector3d(0, 0, 1.5), Eigen::Vector3d(0, 15, 1.5));
  EXPECT_LE(ref.corridor().max_excess(Eigen::Vector3d(0, 0, 1.5)), 0.0);
  EXPECT_NEAR(ref.corridor().max_excess(Eigen::Vector3d(0, 0.5, floor - 0.05)), 0.05, 1e-9);
  EXPECT_LE(ref.corridor().max_excess(Eigen::Vector3d(0, 0.5, floor + 0.05)), 0.0);
  // Seed near the ceiling: the box reaches 1 m up, above the band.
  one_cycle(ref, Eigen::Vector3d(0, 0, 3.2), Eigen::Vector3d(0, 15, 3.2));
  EXPECT_NEAR(ref.corridor().max_excess(Eigen::Vector3d(0, 0.5, ceiling + 0.05)), 0.05, 1e-9);
  EXPECT_LE(ref.corridor().max_excess(Eigen::Vector3d(0, 0.5, ceiling - 0.05)), 0.0);
  FrontEndReferenceConfig bad = c;
  bad.z_max = bad.z_min;
  EXPECT_THROW(FrontEndReference{bad}, std::invalid_argument);
}

// The MPCC's path is the map's (the A* polyline from p_c), not the vehicle's: a vehicle diving
// at 6 m/s gets a level reference towards the goal that starts at its own position, and past
// the open end (the window edge) the path goes on along its last direction.
TEST(FrontEndReference, PathStartsAtTheVehicleAndDoesNotFollowItsVelocity) {
  FrontEndReference ref(config(false));
  const Eigen::Vector3d p(0, 0, 1.5), goal(0, 60, 1.5);
  Mission m;
  m.start = p;
  m.goal = goal;
  Eigen::VectorXd x = hover_at(p);
  x.segment<3>(7) = Eigen::Vector3d(0.0, 3.0, -6.0);  // diving
  ref.reset(m, x);
  const SensedCloud sensed;
  ControllerInput in;
  in.state = &x;
  in.sensed = &sensed;
  const double theta_0 = 7.0;  // the MPCC's progress of the current state
  ASSERT_TRUE(ref.update(in, theta_0, p));
  Eigen::Vector3d point, tangent;
  ref.sample(theta_0, point, tangent);
  EXPECT_LT((point - p).norm(), 1e-9);
  EXPECT_NEAR(tangent.y(), 1.0, 1e-3);  // towards the goal, level
  EXPECT_LT(std::abs(tangent.z()), 0.02);
  const double end = ref.remaining(theta_0);  // the window edge, ~20 m ahead
  ref.sample(theta_0 + end + 5.0, point, tangent);
  EXPECT_NEAR(point.y(), end + 5.0, 0.1);
  EXPECT_NEAR(tangent.norm(), 1.0, 1e-9);
}

TEST(FrontEndReference, PathEndsBeforeUnobservedSpace) {
  const Eigen::Vector3d p(0, 0, 1.5), goal(0, 60, 1.5);
  // Without the limit the plan's end is the window's edge (the goal lies beyond it): the
  // vehicle must be able to stop there, 20 m ahead in the 40 m window, to a voxel or two.
  FrontEndReference open(config(false));
  one_cycle(open, p, goal);
  EXPECT_NEAR(open.remaining(open.project(p)), 20.0, 0.3);
  // With it: rays without a return are free for no_return_range (25 m), so the usable path ends
  // one margin before the first unobserved cell, short of the 20 m window edge or at it.
  FrontEndReferenceConfig c = config(true);
  FrontEndReference seen(c);
  one_cycle(seen, p, goal);
  const double left = seen.remaining(seen.project(p));
  ASSERT_TRUE(std::isfinite(left));
  EXPECT_GT(left, 5.0);
  EXPECT_LT(left, c.no_return_range);
}

// Visibility along the path: with one traced ray of each kind per frame the sampled subset sees
// almost nothing, so the usable path ends a few metres out; the path samples the sensor saw
// through to (no occupied voxel on the way, within range) make the path observed up to the
// window's edge (20 m), and not beyond the range.
TEST(FrontEndReference, PathIsObservedWhereTheSensorSawThroughToIt) {
  const Eigen::Vector3d p(0, 0, 1.5), goal(0, 60, 1.5);
  const auto remaining_after_two_frames = [&](bool visibility, double range) {
    FrontEndReferenceConfig c = config(true);
    c.observed_rays_per_frame = 1;
    c.no_return_range = range;
    c.path_visibility = visibility;
    FrontEndReference ref(c);
    Mission m;
    m.start = p;
    m.goal = goal;
    const Eigen::VectorXd x = hover_at(p);
    ref.reset(m, x);
    const sim::Lidar lidar{sim::LidarConfig{}};
    const SensedCloud sensed;
    ControllerInput in;
    in.state = &x;
    in.sensed = &sensed;
    // The first frame has no path yet to look along; the second looks along the first's plan.
    for (std::uint64_t k = 0; k < 2; ++k) {
      const sim::LidarFrame frame =
          lidar.scan(sim::EmptyWorld(), p, Eigen::Quaterniond::Identity(), k);
      in.frame = &frame;
      EXPECT_TRUE(ref.update(in, 0.0, p));
    }
    return ref.remaining(ref.project(p));
  };
  const double subset_only = remaining_after_two_frames(false, 30.0);
  const double along_path = remaining_after_two_frames(true, 30.0);
  const double short_range = remaining_after_two_frames(true, 8.0);
  EXPECT_LT(subset_only, 5.0);
  EXPECT_NEAR(along_path, 20.0, 0.3);       // the window's edge: all of the path was seen
  EXPECT_GT(short_range, 8.0 - 1.0 - 0.5);  // seen up to the range, less the 1 m margin
  EXPECT_LT(short_range, 8.0);
}

// Observed cells at the centres of the 0.4 m cells of the box [lo, hi].
int observed_cells(const ObservedSpace& o, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  int n = 0;
  for (double x = lo.x(); x <= hi.x(); x += o.cell())
    for (double y = lo.y(); y <= hi.y(); y += o.cell())
      for (double z = lo.z(); z <= hi.z(); z += o.cell()) n += o.observed({x, y, z}) ? 1 : 0;
  return n;
}

// A trunk on the straight line to the goal: the path bends round it. Each corner is a vertex of
// the sampled path (the tangents before and after it turn by its angle), and its clearance is
// the vertex's distance to the trunk's surface less the robot, to the LiDAR's sampling of the
// surface (the map keeps returns, one per 0.1 m voxel). A straight path has no corner.
TEST(FrontEndReference, CornersAreThePathsTurnsWithTheirDistanceToTheObstacle) {
  const Eigen::Vector3d p(0, 0, 1.5), goal(0, 12, 1.5);
  const Eigen::Vector2d centre(0.0, 6.0);
  const double radius = 0.5;
  const sim::CylinderWorld trunk({sim::Cylinder{centre, radius, 0, 6}}, false, "trunk");
  const FrontEndReferenceConfig c = config(true);
  FrontEndReference ref(c);
  one_cycle(ref, p, goal, trunk);
  ASSERT_GE(ref.corners().size(), 1u);
  const double robot = c.front_end.fallback_robot_radius;
  double nearest = 1.0;
  for (const PathCorner& k : ref.corners()) {
    Eigen::Vector3d a, b, ta, tb, v, tv;
    ref.sample(k.theta - 0.05, a, ta);
    ref.sample(k.theta + 0.05, b, tb);
    ref.sample(k.theta, v, tv);
    EXPECT_NEAR(k.angle, std::acos(std::clamp(ta.dot(tb), -1.0, 1.0)), 1e-9);
    EXPECT_GT(k.angle, 5.0 * std::numbers::pi / 180.0);
    const double surface = (v.head<2>() - centre).norm() - radius;
    const double expected = std::clamp(surface - robot, 0.0, 1.0);
    // The Mid-360 pattern's returns lie up to ~0.15 m apart on the trunk at this range.
    EXPECT_NEAR(k.clearance, expected, 0.15) << "vertex " << v.transpose();
    nearest = std::min(nearest, k.clearance);
  }
  EXPECT_LT(nearest, 0.9);  // a vertex beside the trunk, not only ones the 1 m cap hides
  one_cycle(ref, p, goal);  // the empty world: the straight line
  EXPECT_EQ(ref.corners().size(), 0u);
}

TEST(FrontEndReference, BlindZoneRaysDoNotSeeBehindTheSurfaceThatStoppedThem) {
  // A 1 m trunk whose surface is 0.05 m from the sensor: the rays towards it stop inside the
  // 0.1 m blind zone and return nothing. They are not rays without a return (free to 25 m): the
  // space behind the trunk is unseen. Before the frame said which rays were blind, they were
  // traced to 25 m and marked the whole shadow as observed.
  const Eigen::Vector3d p(0, 0, 1.5);
  const sim::CylinderWorld trunk({sim::Cylinder{{1.05, 0}, 1.0, 0, 6}}, false, "trunk");
  FrontEndReference ref(config(true));
  one_cycle(ref, p, Eigen::Vector3d(0, 15, 1.5), trunk);
  const ObservedSpace& o = ref.observed_space();
  const int shadow = observed_cells(o, {2.6, -0.6, 1.4}, {15, 0.6, 3.0});
  const int open_side = observed_cells(o, {-15, -0.6, 1.4}, {-2.6, 0.6, 3.0});
  EXPECT_EQ(shadow, 0) << "cells behind the trunk marked as seen";
  EXPECT_GT(open_side, 20) << "the free side must be seen (the check above is not vacuous)";
}

// A frame's rays are traced over the observed_spread_cycles cycles after its own: nothing is
// marked in the frame's cycle, the marks grow cycle by cycle, and after the spread they are the
// cells one cycle traces with the spread off (the same rays). The next frame traces other rays
// of the same pattern (rotating subset): more cells are seen from the same pose.
TEST(FrontEndReference, FrameRaysAreTracedOverTheCyclesAfterTheFrame) {
  const Eigen::Vector3d p(0, 0, 1.5), goal(0, 15, 1.5);
  const sim::CylinderWorld trees(
      {sim::Cylinder{{3.0, 2.0}, 0.4, 0, 6}, sim::Cylinder{{-4.0, 6.0}, 0.3, 0, 6}}, false,
      "trees");
  FrontEndReference at_once(config(true));
  one_cycle(at_once, p, goal, trees);
  const std::size_t all = at_once.observed_space().marked();
  ASSERT_GT(all, 100u);

  FrontEndReferenceConfig c = config(true);
  c.observed_spread_cycles = 9;
  FrontEndReference spread(c);
  Mission m;
  m.start = p;
  m.goal = goal;
  const Eigen::VectorXd x = hover_at(p);
  spread.reset(m, x);
  const sim::Lidar lidar{sim::LidarConfig{}};
  const SensedCloud sensed;
  ControllerInput in;
  in.state = &x;
  in.sensed = &sensed;
  const sim::LidarFrame frame = lidar.scan(trees, p, Eigen::Quaterniond::Identity(), 0);
  in.frame = &frame;
  ASSERT_TRUE(spread.update(in, 0.0, p));
  EXPECT_EQ(spread.observed_space().marked(), 0u);
  in.frame = nullptr;
  std::size_t before = 0;
  for (int k = 0; k < c.observed_spread_cycles; ++k) {
    ASSERT_TRUE(spread.update(in, 0.0, p));
    const std::size_t now = spread.observed_space().marked();
    EXPECT_GT(now, before) << "cycle " << k << " traced nothing";
    before = now;
  }
  EXPECT_EQ(before, all);
  for (double xx = -20; xx <= 20; xx += 0.4)
    for (double yy = -20; yy <= 20; yy += 0.4)
      for (double zz = 0.9; zz <= 3.6; zz += 0.4) {
        const Eigen::Vector3d q(xx, yy, zz);
        ASSERT_EQ(spread.observed_space().observed(q), at_once.observed_space().observed(q))
            << q.transpose();
      }
  ASSERT_TRUE(spread.update(in, 0.0, p));  // nothing left to trace
  EXPECT_EQ(spread.observed_space().marked(), all);
  // The next frame (same pose, same pattern) traces other rays, first what was left.
  const sim::LidarFrame next = lidar.scan(trees, p, Eigen::Quaterniond::Identity(), 1);
  in.frame = &next;
  ASSERT_TRUE(spread.update(in, 0.0, p));
  in.frame = nullptr;
  for (int k = 0; k < c.observed_spread_cycles; ++k) ASSERT_TRUE(spread.update(in, 0.0, p));
  EXPECT_GT(spread.observed_space().marked(), all);
}

// map_spread_cycles: the frame's points reach the map over that many cycles, starting with the
// frame's own; then the map holds exactly the points of the frame inserted at once.
TEST(FrontEndReference, FramePointsReachTheMapOverTheSpreadCycles) {
  const Eigen::Vector3d p(0, 0, 1.5), goal(0, 15, 1.5);
  const sim::CylinderWorld trees(
      {sim::Cylinder{{3.0, 2.0}, 0.4, 0, 6}, sim::Cylinder{{-4.0, 6.0}, 0.3, 0, 6}}, false,
      "trees");
  const auto points_of = [](const mapping::SlidingVoxelMap& map) {
    std::vector<Eigen::Vector3d> out;
    out.reserve(map.occupiedCount());
    map.queryBox(map.windowMinCorner(), map.windowMaxCorner(), out);
    std::sort(out.begin(), out.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
      return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
    });
    return out;
  };
  for (const bool keep_first : {false, true}) {
    FrontEndReferenceConfig c = config(false);
    c.map.keep_first_point = keep_first;
    FrontEndReference at_once(c);
    one_cycle(at_once, p, goal, trees);
    const std::vector<Eigen::Vector3d> all = points_of(*at_once.map());
    ASSERT_GT(all.size(), 100u);

    c.map_spread_cycles = 3;
    FrontEndReference spread(c);
    FrameCycle cycle(spread, p, goal, trees);
    ControllerInput& in = cycle.in;
    std::size_t before = 0;
    for (int k = 0; k < c.map_spread_cycles; ++k) {
      ASSERT_TRUE(spread.update(in, 0.0, p));
      in.frame = nullptr;
      const std::size_t now = spread.map()->occupiedCount();
      EXPECT_GT(now, before) << "cycle " << k << " inserted nothing";
      if (k + 1 < c.map_spread_cycles) {
        EXPECT_LT(now, all.size()) << "cycle " << k;
      }
      before = now;
    }
    EXPECT_EQ(points_of(*spread.map()), all) << "keep_first " << keep_first;
  }
  FrontEndReferenceConfig bad = config(false);
  bad.map_spread_cycles = 0;
  EXPECT_THROW(FrontEndReference{bad}, std::invalid_argument);
}

// mapping_thread: the frame's update() plans without it (map and observed space as before the
// frame); map() after the step inserts it and traces all its rays, so the next update() sees
// exactly the map and observed space of the frame handled at once in its own cycle.
TEST(FrontEndReference, MappingThreadGivesTheNextCycleTheFrameHandledAtOnce) {
  const Eigen::Vector3d p(0, 0, 1.5), goal(0, 15, 1.5);
  const sim::CylinderWorld trees(
      {sim::Cylinder{{3.0, 2.0}, 0.4, 0, 6}, sim::Cylinder{{-4.0, 6.0}, 0.3, 0, 6}}, false,
      "trees");
  FrontEndReference at_once(config(true));
  one_cycle(at_once, p, goal, trees);
  ASSERT_GT(at_once.map()->occupiedCount(), 100u);
  ASSERT_GT(at_once.observed_space().marked(), 100u);

  FrontEndReferenceConfig c = config(true);
  c.observed_spread_cycles = 9;  // does not apply on the mapping thread
  c.mapping_thread = true;
  FrontEndReference threaded(c);
  FrameCycle cycle(threaded, p, goal, trees);
  ControllerInput& in = cycle.in;
  ASSERT_TRUE(threaded.update(in, 0.0, p));
  EXPECT_EQ(threaded.map()->occupiedCount(), 0u);  // planned on the map before the frame
  EXPECT_EQ(threaded.observed_space().marked(), 0u);
  threaded.map(in);
  EXPECT_EQ(threaded.map()->occupiedCount(), at_once.map()->occupiedCount());
  EXPECT_EQ(threaded.observed_space().marked(), at_once.observed_space().marked());
  for (double xx = -20; xx <= 20; xx += 0.4)
    for (double yy = -20; yy <= 20; yy += 0.4)
      for (double zz = 0.9; zz <= 3.6; zz += 0.4) {
        const Eigen::Vector3d q(xx, yy, zz);
        ASSERT_EQ(threaded.observed_space().observed(q), at_once.observed_space().observed(q))
            << q.transpose();
        ASSERT_EQ(threaded.map()->occupiedAt(q), at_once.map()->occupiedAt(q)) << q.transpose();
      }
  in.frame = nullptr;
  threaded.map(in);  // no frame: nothing to do
  ASSERT_TRUE(threaded.update(in, 0.0, p));
  EXPECT_EQ(threaded.observed_space().marked(), at_once.observed_space().marked());
  EXPECT_EQ(threaded.corridor().size() > 0, true);
}

}  // namespace
}  // namespace loong::scenario
