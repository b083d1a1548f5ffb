#include "sim/world_spec.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "sim/pcd.hpp"
#include "sim/point_cloud_world.hpp"

namespace loong::sim {
namespace {

[[noreturn]] void bad(const std::string& spec, const std::string& why) {
  throw std::invalid_argument("world spec '" + spec + "': " + why);
}

double parse_number(const std::string& spec, std::string_view key, std::string_view text) {
  double v = 0.0;
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || p != text.data() + text.size() || !std::isfinite(v))
    bad(spec, "bad value '" + std::string(text) + "' for " + std::string(key) + " (not a number)");
  return v;
}

std::uint64_t parse_seed(const std::string& spec, std::string_view text) {
  std::uint64_t v = 0;
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || p != text.data() + text.size())
    bad(spec, "bad value '" + std::string(text) + "' for seed (expected a non-negative integer)");
  return v;
}

// "A<sep>B" -> (A, B); the separator is searched after the first character so that the error
// for a leading '-' is "bad value" rather than a confusing split.
std::pair<double, double> parse_pair(const std::string& spec, std::string_view key,
                                     std::string_view text, char sep) {
  const auto at = text.find(sep, 1);
  if (at == std::string_view::npos)
    bad(spec, "bad value '" + std::string(text) + "' for " + std::string(key) + " (expected A" +
                  std::string(1, sep) + "B)");
  return {parse_number(spec, key, text.substr(0, at)),
          parse_number(spec, key, text.substr(at + 1))};
}

std::vector<std::pair<std::string_view, std::string_view>> key_values(const std::string& spec,
                                                                      std::string_view body) {
  std::vector<std::pair<std::string_view, std::string_view>> out;
  std::size_t pos = 0;
  while (pos <= body.size()) {
    const std::size_t comma = std::min(body.find(',', pos), body.size());
    const std::string_view item = body.substr(pos, comma - pos);
    const std::size_t eq = item.find('=');
    if (item.empty()) bad(spec, "empty item (stray comma?)");
    if (eq == std::string_view::npos || eq == 0)
      bad(spec, "item '" + std::string(item) + "' is not key=value");
    for (const auto& kv : out)
      if (kv.first == item.substr(0, eq))
        bad(spec, "key '" + std::string(kv.first) + "' given twice");
    out.emplace_back(item.substr(0, eq), item.substr(eq + 1));
    pos = comma + 1;
  }
  return out;
}

}  // namespace

WorldSpec parse_world_spec(const std::string& spec) {
  WorldSpec w;
  const std::string_view s(spec);
  const std::size_t colon = s.find(':');
  const std::string_view kind = s.substr(0, colon);
  const std::string_view body =
      colon == std::string_view::npos ? std::string_view() : s.substr(colon + 1);
  if (kind == "empty") {
    if (colon != std::string_view::npos) bad(spec, "'empty' takes no parameters");
    w.kind = WorldSpec::Kind::empty;
    return w;
  }
  if (kind == "map") {
    if (body.empty()) bad(spec, "map needs a path: map:PATH.pcd");
    w.kind = WorldSpec::Kind::map;
    w.map_path = std::string(body);
    return w;
  }
  if (kind != "forest" && kind != "time-critical")
    bad(spec, "unknown world kind '" + std::string(kind) +
                  "' (expected empty, map:PATH, forest:seed=S,... or time-critical:seed=S)");
  if (body.empty()) bad(spec, "missing seed (e.g. " + std::string(kind) + ":seed=1)");
  const bool forest = kind == "forest";
  w.kind = forest ? WorldSpec::Kind::forest : WorldSpec::Kind::time_critical;
  bool have_seed = false;
  std::uint64_t seed = 0;
  ForestParams fp;
  for (const auto& [key, value] : key_values(spec, body)) {
    if (key == "seed") {
      seed = parse_seed(spec, value);
      have_seed = true;
    } else if (forest && key == "density") {
      fp.density = parse_number(spec, key, value);
      if (fp.density < 0.0 || fp.density > 10.0) bad(spec, "density must be in [0, 10] per m^2");
    } else if (forest && key == "radius") {
      std::tie(fp.radius_min, fp.radius_max) = parse_pair(spec, key, value, '-');
      if (!(fp.radius_min > 0.0) || fp.radius_max < fp.radius_min || fp.radius_max > 50.0)
        bad(spec, "radius range '" + std::string(value) + "' must satisfy 0 < A <= B <= 50 m");
    } else if (forest && key == "height") {
      std::tie(fp.height_min, fp.height_max) = parse_pair(spec, key, value, '-');
      if (!(fp.height_min > 0.0) || fp.height_max < fp.height_min || fp.height_max > 1000.0)
        bad(spec, "height range '" + std::string(value) + "' must satisfy 0 < A <= B <= 1000 m");
    } else if (forest && key == "size") {
      std::tie(fp.size_x, fp.size_y) = parse_pair(spec, key, value, 'x');
      if (!(fp.size_x > 0.0) || !(fp.size_y > 0.0) || fp.size_x > 1e4 || fp.size_y > 1e4)
        bad(spec, "size '" + std::string(value) + "' must be positive, at most 10000 m per side");
    } else {
      bad(spec, "unknown key '" + std::string(key) + "' for " + std::string(kind) + " (expected " +
                    (forest ? "seed, density, radius, height, size" : "seed") + ")");
    }
  }
  if (!have_seed) bad(spec, "missing seed (e.g. " + std::string(kind) + ":seed=1)");
  if (forest && (fp.size_x < 2.0 * fp.radius_max || fp.size_y < 2.0 * fp.radius_max))
    bad(spec, "size " + std::to_string(fp.size_x) + " x " + std::to_string(fp.size_y) +
                  " m is narrower than a trunk (2 * radius max = " +
                  std::to_string(2.0 * fp.radius_max) + " m)");
  // Density and size multiply: bound the product here, before any world is built.
  if (forest && forest_tree_target(fp) > static_cast<double>(kMaxForestTrees))
    bad(spec, "the forest asks for " +
                  std::to_string(static_cast<long long>(forest_tree_target(fp))) +
                  " trees (density * size), at most " + std::to_string(kMaxForestTrees));
  if (forest) {
    fp.seed = seed;
    w.forest = fp;
  } else {
    w.forest = time_critical_params(seed);
  }
  return w;
}

std::unique_ptr<World> make_world(const WorldSpec& spec) {
  switch (spec.kind) {
    case WorldSpec::Kind::empty:
      return std::make_unique<EmptyWorld>();
    case WorldSpec::Kind::map:
      return std::make_unique<PointCloudWorld>(load_pcd(spec.map_path), spec.map_resolution);
    case WorldSpec::Kind::forest:
      return make_forest_world(spec.forest);
    case WorldSpec::Kind::time_critical:
      return make_time_critical_world(spec.forest.seed);
  }
  throw std::logic_error("make_world: unhandled world kind");
}

std::unique_ptr<World> make_world(const std::string& spec) {
  return make_world(parse_world_spec(spec));
}

}  // namespace loong::sim
