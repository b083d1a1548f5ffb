// World specifications: accepted forms build the right world; errors name the bad key/value.
#include <gtest/gtest.h>

#include <filesystem>

#include "sim/cylinder_world.hpp"
#include "sim/pcd.hpp"
#include "sim/point_cloud_world.hpp"
#include "sim/world_spec.hpp"

namespace {

using namespace loong::sim;

void expect_error(const std::string& spec, const std::string& fragment) {
  try {
    parse_world_spec(spec);
    FAIL() << "accepted: " << spec;
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'" + spec + "'"), std::string::npos) << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << "'" << fragment << "' not in: " << msg;
  }
}

TEST(WorldSpec, ParsesForestKeys) {
  const WorldSpec s =
      parse_world_spec("forest:seed=42,density=0.08,radius=0.3-0.7,height=2-6,size=40x25");
  EXPECT_EQ(s.kind, WorldSpec::Kind::forest);
  EXPECT_EQ(s.forest.seed, 42u);
  EXPECT_EQ(s.forest.density, 0.08);
  EXPECT_EQ(s.forest.radius_min, 0.3);
  EXPECT_EQ(s.forest.radius_max, 0.7);
  EXPECT_EQ(s.forest.height_min, 2.0);
  EXPECT_EQ(s.forest.height_max, 6.0);
  EXPECT_EQ(s.forest.size_x, 40.0);
  EXPECT_EQ(s.forest.size_y, 25.0);
  const auto w = make_world(s);
  const auto* cw = dynamic_cast<const CylinderWorld*>(w.get());
  ASSERT_NE(cw, nullptr);
  EXPECT_EQ(cw->cylinders().size(), 80u);  // 0.08 * 40 * 25
  EXPECT_LE(w->bounds().max().x(), 20.0);
}

TEST(WorldSpec, OtherKinds) {
  EXPECT_EQ(parse_world_spec("empty").kind, WorldSpec::Kind::empty);
  EXPECT_FALSE(make_world("empty")->raycast({0, 0, 0}, {1, 0, 0}, 100));
  const WorldSpec tc = parse_world_spec("time-critical:seed=3");
  EXPECT_EQ(tc.kind, WorldSpec::Kind::time_critical);
  EXPECT_EQ(tc.forest.size_y, 120.0);
  const WorldSpec m = parse_world_spec("map:/some/dir/a,b.pcd");
  EXPECT_EQ(m.kind, WorldSpec::Kind::map);
  EXPECT_EQ(m.map_path, "/some/dir/a,b.pcd");  // the path is taken whole
}

TEST(WorldSpec, MapBuildsPointCloudWorld) {
  const auto path = (std::filesystem::temp_directory_path() / "loong_spec_map.pcd").string();
  save_pcd(path, {{0.05, 0.05, 0.05}, {1.05, 0.05, 0.05}}, PcdEncoding::binary);
  const auto w = make_world("map:" + path);
  const auto* pw = dynamic_cast<const PointCloudWorld*>(w.get());
  ASSERT_NE(pw, nullptr);
  EXPECT_EQ(pw->occupied_count(), 2u);
  EXPECT_THROW(make_world("map:/nonexistent/x.pcd"), std::runtime_error);
}

TEST(WorldSpec, ErrorsNameTheProblem) {
  expect_error("forst:seed=1", "unknown world kind 'forst'");
  expect_error("forest", "missing seed");
  expect_error("forest:density=0.1", "missing seed");
  expect_error("forest:seed=abc", "bad value 'abc' for seed");
  expect_error("forest:seed=1,densty=0.1", "unknown key 'densty'");
  expect_error("forest:seed=1,density=x", "bad value 'x' for density");
  expect_error("forest:seed=1,density=50", "density must be in [0, 10]");
  expect_error("forest:seed=1,radius=0.5", "bad value '0.5' for radius");
  expect_error("forest:seed=1,radius=0.9-0.5", "radius range '0.9-0.5'");
  expect_error("forest:seed=1,height=1-x", "bad value 'x' for height");
  expect_error("forest:seed=1,size=40", "bad value '40' for size");
  expect_error("forest:seed=1,size=0x10", "size '0x10'");
  expect_error("forest:seed=1,,density=1", "empty item");
  expect_error("forest:seed=1,seed=2", "key 'seed' given twice");
  expect_error("forest:seed", "not key=value");
  expect_error("time-critical:seed=1,density=0.1", "unknown key 'density' for time-critical");
  expect_error("empty:x=1", "takes no parameters");
  expect_error("map:", "needs a path");
}

// Density and size multiply: the product is bounded at parse time (it once passed the parser
// and was only caught, at 2 million trees, while building the world).
TEST(WorldSpec, TreeCountIsBoundedAtParseTime) {
  expect_error("forest:seed=1,density=10,size=10000x10000",
               "the forest asks for 1000000000 trees (density * size), at most 100000");
  expect_error("forest:seed=1,density=0.5,size=500x500", "asks for 125000 trees");
  EXPECT_EQ(parse_world_spec("forest:seed=1,density=0.1,size=1000x1000").forest.density, 0.1);
  expect_error("forest:seed=1,radius=0.5-100",
               "radius range '0.5-100' must satisfy 0 < A <= B <= 50 m");
  expect_error("forest:seed=1,height=1-1e9", "height range '1-1e9'");
}

// Found by fuzzing: an area narrower than the widest trunk put trunks outside it.
TEST(WorldSpec, AreaMustHoldATrunk) {
  expect_error(
      "forest:seed=3,density=8.10,radius=0.2-0.7,height=2-6,size=.1x25",
      "size 0.100000 x 25.000000 m is narrower than a trunk (2 * radius max = 1.400000 m)");
  ForestParams p;
  p.size_x = 0.1;
  try {
    (void)generate_forest(p);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at least one trunk diameter"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(parse_world_spec("forest:seed=1,size=1x1").forest.size_x, 1.0);  // radius max 0.5
}

}  // namespace
