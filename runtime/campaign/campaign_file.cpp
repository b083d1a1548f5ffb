#include "campaign/campaign_file.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "airframe/airframe.hpp"
#include "config/yaml_reader.hpp"
#include "plot/atomic_file.hpp"

namespace loong::campaign {
namespace {

namespace fs = std::filesystem;
using config::YamlReader;
using Entries = std::map<std::string, YAML::Node>;

constexpr bool kOpen = true, kClosed = false;

const YAML::Node* find(const Entries& e, const char* key) {
  const auto it = e.find(key);
  return it == e.end() ? nullptr : &it->second;
}

struct Reader {
  const YamlReader& r;
  fs::path base;

  const YAML::Node& need(const Entries& e, const YAML::Node& at, const std::string& path,
                         const char* key) const {
    const YAML::Node* n = find(e, key);
    if (!n) r.fail(at, path + "." + key, "required key is missing");
    return *n;
  }
  std::string text(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar() || n.Scalar().empty()) r.fail(n, path, "expected a non-empty text");
    return n.Scalar();
  }
  std::string name(const YAML::Node& n, const std::string& path) const {
    const std::string s = text(n, path);
    for (const char c : s)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-')
        r.fail(n, path, fmt::format("'{}': a name holds only letters, digits, '_' and '-'", s));
    if (s.size() > 64) r.fail(n, path, "a name has at most 64 characters");
    return s;
  }
  int whole(const YAML::Node& n, const std::string& path, double lo, double hi) const {
    const double v = r.number(n, path, lo, hi, kClosed);
    if (v != std::floor(v)) r.fail(n, path, fmt::format("expected a whole number, got {}", v));
    return static_cast<int>(v);
  }
  Eigen::Vector3d point(const YAML::Node& n, const std::string& path) const {
    if (!n.IsSequence() || n.size() != 3) r.fail(n, path, "expected [x, y, z] (metres)");
    Eigen::Vector3d p;
    for (int i = 0; i < 3; ++i)
      p[i] = r.number(n[i], fmt::format("{}[{}]", path, i), -1e6, 1e6, kClosed);
    return p;
  }
  fs::path file(const YAML::Node& n, const std::string& path) const {
    const fs::path p = text(n, path);
    const fs::path full = (p.is_absolute() ? p : base / p).lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(full, ec))
      r.fail(n, path, fmt::format("no such file '{}'", full.string()));
    return full;
  }
  // A `map:PATH` world gets its path resolved and checked; the rest is checked by
  // sim::parse_world_spec when a trial flies it.
  std::string world(const YAML::Node& n, const std::string& path) const {
    const std::string w = text(n, path);
    const std::string prefix = "map:";
    if (w.rfind(prefix, 0) != 0) {
      for (const char* kind : {"empty", "forest:", "time-critical:"})
        if (w.rfind(kind, 0) == 0) return w;
      r.fail(n, path,
             fmt::format("'{}': expected empty, map:PATH.pcd, forest:... or time-critical:...", w));
    }
    const fs::path p = w.substr(prefix.size());
    const fs::path full = (p.is_absolute() ? p : base / p).lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(full, ec))
      r.fail(n, path, fmt::format("no such map file '{}'", full.string()));
    return prefix + full.string();
  }
};

Scenario read_scenario(const Reader& rd, const YAML::Node& n, const std::string& path) {
  const Entries e = rd.r.entries(
      n, path,
      {"name", "label", "world", "start", "goal", "start_goal", "trials", "seed", "time_limit"});
  Scenario s;
  s.name = rd.name(rd.need(e, n, path, "name"), path + ".name");
  s.label = find(e, "label") ? rd.text(*find(e, "label"), path + ".label") : s.name;
  s.world = rd.world(rd.need(e, n, path, "world"), path + ".world");
  if (const YAML::Node* t = find(e, "trials")) s.trials = rd.whole(*t, path + ".trials", 1, 10000);
  if (const YAML::Node* t = find(e, "seed"))
    s.seed = static_cast<std::uint64_t>(rd.whole(*t, path + ".seed", 0, 1e9));
  if (const YAML::Node* t = find(e, "time_limit"))
    s.time_limit = rd.r.number(*t, path + ".time_limit", 0.0, 3600.0, kOpen);
  const YAML::Node* rule = find(e, "start_goal");
  if (rule) {
    if (find(e, "start") || find(e, "goal"))
      rd.r.fail(*rule, path + ".start_goal", "give either start and goal or start_goal, not both");
    const std::string rp = path + ".start_goal";
    const Entries g = rd.r.entries(*rule, rp, {"rule", "centre", "radius", "height"});
    const int kind = rd.r.choice(rd.need(g, *rule, rp, "rule"), rp + ".rule", {"opposite_sides"});
    (void)kind;
    s.start_goal = Scenario::StartGoal::opposite_sides;
    if (const YAML::Node* c = find(g, "centre")) {
      if (!c->IsSequence() || c->size() != 2) rd.r.fail(*c, rp + ".centre", "expected [x, y]");
      for (int i = 0; i < 2; ++i)
        s.centre[i] = rd.r.number((*c)[i], fmt::format("{}.centre[{}]", rp, i), -1e6, 1e6, kClosed);
    }
    if (const YAML::Node* v = find(g, "radius"))
      s.radius = rd.r.number(*v, rp + ".radius", 0.0, 1e5, kOpen);
    if (const YAML::Node* v = find(g, "height"))
      s.height = rd.r.number(*v, rp + ".height", -1e3, 1e3, kClosed);
  } else {
    s.start = rd.point(rd.need(e, n, path, "start"), path + ".start");
    s.goal = rd.point(rd.need(e, n, path, "goal"), path + ".goal");
    if ((s.goal - s.start).norm() < 1e-9)
      rd.r.fail(*find(e, "goal"), path + ".goal", "goal equals start");
  }
  return s;
}

Configuration read_configuration(const Reader& rd, const YAML::Node& n, const std::string& path,
                                 const std::string& origin) {
  const Entries e =
      rd.r.entries(n, path,
                   {"name", "label", "airframe", "runtime_config", "runtime", "corridor_stages",
                    "progress_speed_max", "trajectory_reuse", "waypoints"});
  Configuration c;
  c.name = rd.name(rd.need(e, n, path, "name"), path + ".name");
  c.label = find(e, "label") ? rd.text(*find(e, "label"), path + ".label") : c.name;
  if (const YAML::Node* a = find(e, "airframe")) c.airframe = rd.file(*a, path + ".airframe");
  if (const YAML::Node* f = find(e, "runtime_config"))
    c.runtime = config::load_runtime_config(rd.file(*f, path + ".runtime_config").string());
  if (const YAML::Node* in = find(e, "runtime")) {
    if (!in->IsMap())
      rd.r.fail(*in, path + ".runtime", "expected a mapping of runtime config keys");
    // The inline keys are read by the runtime config reader itself, on top of the file's.
    c.runtime =
        config::runtime_config_from_node(*in, origin + " (" + path + ".runtime)", c.runtime);
  }
  if (const YAML::Node* g = find(e, "corridor_stages"))
    c.corridor_stages = rd.whole(*g, path + ".corridor_stages", 1, 1000);
  if (const YAML::Node* v = find(e, "progress_speed_max"))
    c.progress_speed_max = rd.r.number(*v, path + ".progress_speed_max", 0.0, 1000.0, kOpen);
  if (const YAML::Node* t = find(e, "trajectory_reuse"))
    c.runtime.frontend.trajectory_reuse = rd.r.boolean(*t, path + ".trajectory_reuse");
  if (const YAML::Node* w = find(e, "waypoints"))
    c.runtime.frontend.waypoints = static_cast<config::WaypointPlacement>(
        rd.r.choice(*w, path + ".waypoints", {"chebyshev_center", "seed_overlap_midpoint"}));
  return c;
}

PaperNumbers read_paper(const Reader& rd, const YAML::Node& n, const std::string& path) {
  const Entries e = rd.r.entries(
      n, path,
      {"successes", "trials", "avg_speed", "avg_peak_speed", "avg_flight_time", "compute_ms"});
  PaperNumbers p;
  if (const YAML::Node* v = find(e, "successes"))
    p.successes = rd.whole(*v, path + ".successes", 0, 1e6);
  if (const YAML::Node* v = find(e, "trials")) p.trials = rd.whole(*v, path + ".trials", 1, 1e6);
  if (p.successes && p.trials && *p.successes > *p.trials)
    rd.r.fail(n, path + ".successes", "more successes than trials");
  const auto num = [&](const char* k, std::optional<double>& out) {
    if (const YAML::Node* v = find(e, k)) out = rd.r.number(*v, path + "." + k, 0.0, 1e6, kClosed);
  };
  num("avg_speed", p.avg_speed);
  num("avg_peak_speed", p.avg_peak_speed);
  num("avg_flight_time", p.avg_flight_time);
  num("compute_ms", p.compute_ms);
  return p;
}

const YAML::Node& list(const Reader& rd, const Entries& top, const YAML::Node& root,
                       const char* key) {
  const YAML::Node& n = rd.need(top, root, "", key);
  if (!n.IsSequence() || n.size() == 0) rd.r.fail(n, key, "expected a non-empty list");
  return n;
}

Campaign read(const std::string& text, const std::string& origin, const fs::path& base) {
  if (text.size() > kMaxCampaignBytes)
    throw CampaignError(fmt::format("{}: {} bytes, a campaign file is at most {} bytes", origin,
                                    text.size(), kMaxCampaignBytes));
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw CampaignError(fmt::format("{}:{}: not valid YAML: {}", origin, e.mark.line + 1, e.msg));
  }
  const YamlReader yr(origin);
  const Reader rd{yr, base};
  if (!root || root.IsNull()) throw CampaignError(origin + ": empty campaign file");
  const Entries top =
      yr.entries(root, "", {"campaign", "title", "scenarios", "configurations", "rows"});
  Campaign c;
  c.source = origin;
  c.name = rd.name(rd.need(top, root, "", "campaign"), "campaign");
  c.title = find(top, "title") ? rd.text(*find(top, "title"), "title") : c.name;

  std::set<std::string> names;
  const YAML::Node& sl = list(rd, top, root, "scenarios");
  for (std::size_t i = 0; i < sl.size(); ++i) {
    c.scenarios.push_back(read_scenario(rd, sl[i], fmt::format("scenarios[{}]", i)));
    if (!names.insert(c.scenarios.back().name).second)
      yr.fail(sl[i], fmt::format("scenarios[{}].name", i),
              fmt::format("duplicate scenario name '{}'", c.scenarios.back().name));
  }
  names.clear();
  const YAML::Node& cl = list(rd, top, root, "configurations");
  for (std::size_t i = 0; i < cl.size(); ++i) {
    c.configurations.push_back(
        read_configuration(rd, cl[i], fmt::format("configurations[{}]", i), origin));
    if (!names.insert(c.configurations.back().name).second)
      yr.fail(cl[i], fmt::format("configurations[{}].name", i),
              fmt::format("duplicate configuration name '{}'", c.configurations.back().name));
  }
  const auto index_of = [&](const auto& items, const YAML::Node& n, const std::string& path) {
    const std::string s = rd.text(n, path);
    for (std::size_t i = 0; i < items.size(); ++i)
      if (items[i].name == s) return i;
    std::string known;
    for (const auto& it : items) known += (known.empty() ? "" : ", ") + it.name;
    yr.fail(n, path, fmt::format("no such name '{}' (known: {})", s, known));
  };
  if (const YAML::Node* rl = find(top, "rows")) {
    if (!rl->IsSequence() || rl->size() == 0) yr.fail(*rl, "rows", "expected a non-empty list");
    for (std::size_t i = 0; i < rl->size(); ++i) {
      const YAML::Node& n = (*rl)[i];
      const std::string path = fmt::format("rows[{}]", i);
      const Entries e = yr.entries(n, path, {"id", "label", "scenario", "configuration", "paper"});
      Row row;
      row.scenario = index_of(c.scenarios, rd.need(e, n, path, "scenario"), path + ".scenario");
      row.configuration =
          index_of(c.configurations, rd.need(e, n, path, "configuration"), path + ".configuration");
      row.id = find(e, "id") ? rd.name(*find(e, "id"), path + ".id")
                             : c.scenarios[row.scenario].name + "." +
                                   c.configurations[row.configuration].name;
      row.label = find(e, "label") ? rd.text(*find(e, "label"), path + ".label")
                                   : c.configurations[row.configuration].label;
      if (const YAML::Node* p = find(e, "paper")) row.paper = read_paper(rd, *p, path + ".paper");
      c.rows.push_back(row);
    }
  } else {
    for (std::size_t s = 0; s < c.scenarios.size(); ++s)
      for (std::size_t k = 0; k < c.configurations.size(); ++k)
        c.rows.push_back({.id = c.scenarios[s].name + "." + c.configurations[k].name,
                          .label = c.scenarios[s].label + " / " + c.configurations[k].label,
                          .scenario = s,
                          .configuration = k,
                          .paper = {}});
  }
  std::set<std::string> ids;
  long jobs = 0;
  for (const Row& row : c.rows) {
    if (!ids.insert(row.id).second)
      throw CampaignError(fmt::format("{}: rows: duplicate row id '{}'", origin, row.id));
    jobs += c.scenarios[row.scenario].trials;
  }
  if (jobs > kMaxJobs)
    throw CampaignError(
        fmt::format("{}: {} trials in all, a campaign holds at most {}", origin, jobs, kMaxJobs));
  return c;
}

std::string format_point(const Eigen::Vector3d& p) {
  return fmt::format("{},{},{}", p.x(), p.y(), p.z());
}

// Writes `text` to `path` unless the file already holds exactly that (atomic replace otherwise).
void write_if_changed(const fs::path& path, const std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (in) {
    std::stringstream ss;
    ss << in.rdbuf();
    if (ss.str() == text) return;
  }
  fs::create_directories(path.parent_path());
  plot::write_file_atomically(path.string(), text);
}

// The airframe of `c` with its solver ablations, as a file the airframe reader accepts; the
// name gets a suffix so that the derived solver's symbols never meet the original's.
std::string derived_airframe(const Configuration& c, const fs::path& source) {
  YAML::Node af = YAML::LoadFile(source.string());
  std::string suffix;
  if (c.corridor_stages) {
    af["mpcc"]["corridor_stages"] = *c.corridor_stages;
    suffix += fmt::format("_g{}", *c.corridor_stages);
  }
  if (c.progress_speed_max) {
    af["limits"]["progress_speed_max"] = *c.progress_speed_max;
    suffix += fmt::format("_v{}", static_cast<long>(std::lround(*c.progress_speed_max)));
  }
  af["name"] = af["name"].as<std::string>() + suffix;
  YAML::Emitter out;
  out << af;
  std::string text =
      fmt::format("# {} with {}; written by loong campaign\n", source.string(), suffix.substr(1)) +
      out.c_str() + "\n";
  try {
    airframe::parse_airframe(text, source.string() + " (" + c.name + ")");
  } catch (const std::exception& e) {
    throw CampaignError(
        fmt::format("configuration '{}': the derived airframe is invalid: {}", c.name, e.what()));
  }
  return text;
}

}  // namespace

Campaign parse_campaign(const std::string& yaml_text, const std::string& origin,
                        const fs::path& base_dir) {
  try {
    return read(yaml_text, origin, base_dir);
  } catch (const config::RuntimeConfigError& e) {
    throw CampaignError(e.what());
  } catch (const YAML::Exception& e) {
    throw CampaignError(fmt::format("{}:{}: {}", origin, e.mark.line + 1, e.msg));
  }
}

Campaign load_campaign(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CampaignError(fmt::format("{}: cannot open the campaign file", path.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_campaign(ss.str(), path.string(), fs::absolute(path).parent_path());
}

std::vector<Job> prepare_jobs(const Campaign& campaign, const fs::path& out_dir,
                              const fs::path& default_airframe) {
  const fs::path out = fs::absolute(out_dir).lexically_normal();
  // Per configuration: its airframe file and its runtime settings file.
  std::vector<std::string> airframes, configs;
  for (const Configuration& c : campaign.configurations) {
    const fs::path src = c.airframe.empty() ? default_airframe : c.airframe;
    if (c.corridor_stages || c.progress_speed_max) {
      const fs::path p = out / "airframes" / (c.name + ".yaml");
      write_if_changed(p, derived_airframe(c, src));
      airframes.push_back(p.string());
    } else {
      airframes.push_back(src.string());
    }
    const fs::path cp = out / "configs" / (c.name + ".yaml");
    write_if_changed(cp, fmt::format("# runtime settings of configuration '{}' of {}\n", c.name,
                                     campaign.source) +
                             config::runtime_config_yaml(c.runtime));
    configs.push_back(cp.string());
  }
  std::vector<Job> jobs;
  for (std::size_t r = 0; r < campaign.rows.size(); ++r) {
    const Row& row = campaign.rows[r];
    const Scenario& s = campaign.scenarios[row.scenario];
    const int digits = s.trials > 100 ? static_cast<int>(std::to_string(s.trials - 1).size()) : 2;
    for (int t = 0; t < s.trials; ++t) {
      Job j;
      j.id = fmt::format("{}-{:0{}d}", row.id, t, digits);
      j.row = r;
      j.trial = t;
      j.world = s.world;
      const std::uint64_t trial_seed = s.seed + static_cast<std::uint64_t>(t);
      for (std::size_t at; (at = j.world.find("{trial_seed}")) != std::string::npos;)
        j.world.replace(at, 12, std::to_string(trial_seed));
      int trials = s.trials, index = t;
      if (s.start_goal == Scenario::StartGoal::opposite_sides) {
        // Rounded to cm as scripts/campaigns.sh does, so the commands read like hand-written ones.
        const double a = t * 2.39996323;
        const auto cm = [](double v) { return std::round(v * 100.0) / 100.0; };
        const double dx = cm(s.radius * std::cos(a)), dy = cm(s.radius * std::sin(a));
        j.start = {s.centre.x() + dx, s.centre.y() + dy, s.height};
        j.goal = {s.centre.x() - dx, s.centre.y() - dy, s.height};
        trials = 1;
        index = 0;
      } else {
        j.start = s.start;
        j.goal = s.goal;
      }
      j.result = "trials/" + j.id + ".json";
      const Configuration& c = campaign.configurations[row.configuration];
      j.sim_args = {"--quiet",
                    "--world",
                    j.world,
                    "--start",
                    format_point(j.start),
                    "--goal",
                    format_point(j.goal),
                    "--trials",
                    std::to_string(trials),
                    "--trial-index",
                    std::to_string(index),
                    "--seed",
                    std::to_string(s.seed),
                    "--airframe",
                    airframes[row.configuration],
                    "--config",
                    configs[row.configuration]};
      if (s.time_limit) {
        j.sim_args.push_back("--time-limit");
        j.sim_args.push_back(fmt::format("{}", *s.time_limit));
      }
      (void)c;
      j.sim_args.push_back("--json");
      j.sim_args.push_back((out / j.result).string());
      jobs.push_back(std::move(j));
    }
  }
  return jobs;
}

}  // namespace loong::campaign
