// Missions and worlds shared by the scenario tests.
#pragma once

#include <memory>
#include <vector>

#include "scenario/mission.hpp"
#include "sim/cylinder_world.hpp"

namespace loong::scenario::fixtures {

// (0, 0, 1.5) -> (0, length, 1.5), heading along +y.
inline Mission mission_along_y(double length) {
  Mission m;
  m.start = {0.0, 0.0, 1.5};
  m.goal = {0.0, length, 1.5};
  m.yaw = heading_to_goal(m.start, m.goal);
  return m;
}

// A pillar of radius 1 m across the straight path at y = 5 (no ground plane: nothing else).
inline std::unique_ptr<sim::CylinderWorld> pillar_world() {
  sim::Cylinder c;
  c.center = {0.0, 5.0};
  c.radius = 1.0;
  c.z_min = 0.0;
  c.z_max = 4.0;
  return std::make_unique<sim::CylinderWorld>(std::vector<sim::Cylinder>{c}, false, "pillar");
}

}  // namespace loong::scenario::fixtures
