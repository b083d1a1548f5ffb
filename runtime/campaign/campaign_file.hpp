#pragma once
// A campaign file (YAML): scenarios (world, start and goal or a start/goal rule, trials, seed) x
// configurations (airframe, runtime configuration, ablation switches), paired into table rows,
// each row flown as one job per trial. Read as strictly as a runtime config file: an unknown or
// duplicate key, a wrong type, a value out of range, an unknown name in a row is a CampaignError
// naming the file, the line, the key and the reason. Paths in the file (airframe, runtime_config,
// the PCD of a `map:` world) are relative to the file's own folder.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "config/runtime_config.hpp"

namespace loong::campaign {

struct CampaignError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The largest campaign file read.
inline constexpr std::size_t kMaxCampaignBytes = 1 << 20;
// The most trials one campaign expands to (a bound against a typo, not a limit of the tool).
inline constexpr int kMaxJobs = 100000;

struct Scenario {
  std::string name;   // [A-Za-z0-9_-]+, unique
  std::string label;  // table text (default: name)
  // A `loong sim --world` spec; "{trial_seed}" is replaced by the trial's seed (seed + trial
  // index), so each trial can fly its own procedural world. A relative `map:` path is resolved.
  std::string world;
  enum class StartGoal { fixed, opposite_sides };
  StartGoal start_goal = StartGoal::fixed;
  // fixed: every trial flies start -> goal; with trials > 1 each start is perturbed as in
  // `loong sim --trials N --seed S` (2 m, 10 deg; scenario::make_trials), trial i as there.
  Eigen::Vector3d start = Eigen::Vector3d::Zero(), goal = Eigen::Vector3d::Zero();
  // opposite_sides (the forest rule of the paper's Table III and scripts/campaigns.sh): trial i
  // starts at centre + radius (cos a_i, sin a_i, 0) with the golden angle a_i = 2.39996323 i and
  // flies to the opposite point, both at `height`; no perturbation.
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 32.0, height = 1.5;
  int trials = 1;
  std::uint64_t seed = 1;
  std::optional<double> time_limit;  // s, `--time-limit` of every trial (else the config's)
};

struct Configuration {
  std::string name, label;
  std::filesystem::path airframe;  // absolute; empty: the shipped default airframe
  // The runtime settings: the file of `runtime_config` (or the defaults) with the inline
  // `runtime:` keys and the ablation switches applied.
  config::RuntimeConfig runtime;
  // Ablations that change the generated solver (a derived airframe, its solver cached).
  std::optional<int> corridor_stages;        // G
  std::optional<double> progress_speed_max;  // v_theta,max, m/s
};

// The paper's numbers of a row (any may be missing).
struct PaperNumbers {
  std::optional<int> successes, trials;
  std::optional<double> avg_speed, avg_peak_speed, avg_flight_time, compute_ms;
};

struct Row {
  std::string id;  // "<scenario>.<configuration>" unless given
  std::string label;
  std::size_t scenario = 0, configuration = 0;
  PaperNumbers paper;
};

struct Campaign {
  std::string name, title;
  std::string source;  // the file it came from
  std::vector<Scenario> scenarios;
  std::vector<Configuration> configurations;
  std::vector<Row> rows;  // `rows:` in file order, else every scenario x configuration
};

// `base_dir` resolves the relative paths of the file; `origin` names it in messages.
Campaign parse_campaign(const std::string& yaml_text, const std::string& origin,
                        const std::filesystem::path& base_dir);
Campaign load_campaign(const std::filesystem::path& path);

// One trial of a row: the `loong sim` arguments that fly it (after the word "sim"), writing
// `result` (relative to the output folder).
struct Job {
  std::string id;  // "<row id>-<trial, 2+ digits>"
  std::size_t row = 0;
  int trial = 0;
  std::string world;  // the trial's world spec (resolved)
  Eigen::Vector3d start = Eigen::Vector3d::Zero(), goal = Eigen::Vector3d::Zero();
  std::string result;  // "trials/<id>.json"
  std::vector<std::string> sim_args;
};

// The jobs of every row in order (row, then trial). Writes what they read into `out_dir`: the
// derived airframe of a configuration with solver ablations (airframes/<configuration>.yaml)
// and each configuration's runtime settings (configs/<configuration>.yaml), atomically and
// only when the content changed, so concurrent or repeated calls agree.
std::vector<Job> prepare_jobs(const Campaign& campaign, const std::filesystem::path& out_dir,
                              const std::filesystem::path& default_airframe);

}  // namespace loong::campaign
