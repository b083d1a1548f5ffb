#include "campaign/campaign_results.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "campaign/campaign_pictures.hpp"
#include "plot/atomic_file.hpp"

namespace loong::campaign {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json opt_json(const std::optional<double>& v) {
  return v ? json(*v) : json(nullptr);
}
json opt_json(const std::optional<int>& v) {
  return v ? json(*v) : json(nullptr);
}

std::optional<double> opt_double(const json& j, const char* key) {
  if (!j.contains(key) || j[key].is_null()) return std::nullopt;
  return j[key].get<double>();
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return {};
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// One row's numbers from its results, in job order.
struct RowStats {
  int jobs = 0, results = 0, successes = 0;
  std::optional<double> avg_speed, avg_peak_speed, avg_flight_time;
  std::map<std::string, int> failures;  // cause -> count
  // Timings (not deterministic).
  double compute_mean_sum = 0.0, compute_p99_max = 0.0, wall_sum = 0.0;
  int compute_n = 0;
};

std::optional<double> mean(const std::vector<double>& v) {
  if (v.empty()) return std::nullopt;
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

std::string num(const std::optional<double>& v, int decimals = 2) {
  return v ? fmt::format("{:.{}f}", *v, decimals) : std::string("–");
}

std::string paper_success(const json& p) {
  if (p["successes"].is_null()) return "–";
  if (p["trials"].is_null()) return std::to_string(p["successes"].get<int>());
  return fmt::format("{}/{}", p["successes"].get<int>(), p["trials"].get<int>());
}

}  // namespace

json manifest_json(const Campaign& c, const std::vector<Job>& jobs) {
  json m;
  m["format"] = "loong-campaign-1";
  m["campaign"] = c.name;
  m["title"] = c.title;
  m["rows"] = json::array();
  for (std::size_t r = 0; r < c.rows.size(); ++r) {
    const Row& row = c.rows[r];
    const Scenario& s = c.scenarios[row.scenario];
    const Configuration& k = c.configurations[row.configuration];
    m["rows"].push_back({{"id", row.id},
                         {"label", row.label},
                         {"scenario", s.name},
                         {"scenario_label", s.label},
                         {"configuration", k.name},
                         {"configuration_label", k.label},
                         {"trials", s.trials},
                         {"flight_band", {k.runtime.frontend.z_min, k.runtime.frontend.z_max}},
                         {"paper",
                          {{"successes", opt_json(row.paper.successes)},
                           {"trials", opt_json(row.paper.trials)},
                           {"avg_speed", opt_json(row.paper.avg_speed)},
                           {"avg_peak_speed", opt_json(row.paper.avg_peak_speed)},
                           {"avg_flight_time", opt_json(row.paper.avg_flight_time)},
                           {"compute_ms", opt_json(row.paper.compute_ms)}}}});
  }
  m["jobs"] = json::array();
  for (const Job& j : jobs) {
    const int index = std::stoi(
        j.sim_args[std::size_t(std::find(j.sim_args.begin(), j.sim_args.end(), "--trial-index") -
                               j.sim_args.begin() + 1)]);
    m["jobs"].push_back({{"id", j.id},
                         {"row", j.row},
                         {"trial", j.trial},
                         {"trial_index", index},
                         {"world", j.world},
                         {"start", {j.start.x(), j.start.y(), j.start.z()}},
                         {"goal", {j.goal.x(), j.goal.y(), j.goal.z()}},
                         {"result", j.result},
                         {"sim_args", j.sim_args}});
  }
  return m;
}

void write_manifest(const fs::path& out, const json& manifest) {
  const fs::path p = out / "campaign.json";
  const std::string text = manifest.dump(1) + "\n";
  const std::string old = read_text(p);
  if (old == text) return;
  if (!old.empty())
    throw CampaignError(fmt::format(
        "{} holds the manifest of another campaign (or of an edited campaign file); its results "
        "would not match: use a fresh --out folder or delete this one",
        p.string()));
  fs::create_directories(out);
  plot::write_file_atomically(p.string(), text);
}

json read_manifest(const fs::path& out) {
  const fs::path p = out / "campaign.json";
  const std::string text = read_text(p);
  if (text.empty())
    throw CampaignError(
        fmt::format("{}: no campaign manifest (run `loong campaign run` or "
                    "`loong campaign jobs` with --out {} first)",
                    p.string(), out.string()));
  try {
    json m = json::parse(text);
    if (m.value("format", "") != "loong-campaign-1")
      throw CampaignError(p.string() + ": not a loong campaign manifest");
    return m;
  } catch (const json::exception& e) {
    throw CampaignError(fmt::format("{}: unreadable manifest: {}", p.string(), e.what()));
  }
}

bool result_complete(const fs::path& file, int trial_index) {
  const std::string text = read_text(file);
  if (text.empty()) return false;
  try {
    const json j = json::parse(text);
    return j.value("trial_index", -1) == trial_index && j.contains("per_trial") &&
           j["per_trial"].is_array() && j["per_trial"].size() == 1;
  } catch (const json::exception&) {
    return false;
  }
}

MergeSummary merge_results(const fs::path& out) {
  const json m = read_manifest(out);
  const json& rows = m["rows"];
  std::vector<RowStats> stats(rows.size());
  std::vector<std::vector<double>> speeds(rows.size()), peaks(rows.size()), times(rows.size());
  std::vector<RowPicture> pictures(rows.size());
  MergeSummary summary;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    pictures[r].id = rows[r]["id"];
    const json band = rows[r].value("flight_band", json::array({1.0, 3.5}));
    pictures[r].z_lo = band[0];
    pictures[r].z_hi = band[1];
    pictures[r].title = fmt::format("{}: {}", m["campaign"].get<std::string>(),
                                    rows[r]["label"].get<std::string>());
  }
  for (const json& job : m["jobs"]) {
    const std::size_t r = job["row"];
    RowStats& st = stats[r];
    ++st.jobs;
    ++summary.jobs;
    RowPicture& pic = pictures[r];
    if (pic.worlds.empty() || pic.worlds.back() != job["world"].get<std::string>())
      pic.worlds.push_back(job["world"]);
    const fs::path file = out / job["result"].get<std::string>();
    if (!result_complete(file, job["trial_index"])) continue;
    ++st.results;
    ++summary.results;
    const json j = json::parse(read_text(file));
    const json& t = j["per_trial"][0];
    const bool ok = t.value("success", false);
    TrialTrack track;
    track.trial = job["trial"];
    track.world = job["world"];
    track.success = ok;
    track.start = Eigen::Vector2d(job["start"][0].get<double>(), job["start"][1].get<double>());
    track.goal = Eigen::Vector2d(job["goal"][0].get<double>(), job["goal"][1].get<double>());
    if (j.contains("track"))
      for (const json& row : j["track"])
        track.points.emplace_back(row[1].get<double>(), row[2].get<double>(), row[3].get<double>(),
                                  row[4].get<double>());
    if (j.contains("corridors")) {
      track.corridors = read_slices(j["corridors"]);
      track.corridor_spacing = j["corridors"].value("spacing", 0.0);
    }
    pic.tracks.push_back(std::move(track));
    if (ok) {
      ++st.successes;
      speeds[r].push_back(t["avg_speed"]);
      peaks[r].push_back(t["peak_speed"]);
      times[r].push_back(t["flight_time"]);
    } else {
      std::string cause = t.value("outcome", "failure");
      if (t.contains("failure") && t["failure"].is_object() && t["failure"].contains("cause"))
        cause = t["failure"]["cause"].get<std::string>();
      ++st.failures[cause];
      pic.tracks.back().cause = cause;
    }
    st.compute_mean_sum += t.value("compute_ms_mean", 0.0);
    st.compute_p99_max = std::max(st.compute_p99_max, t.value("compute_ms_p99", 0.0));
    st.wall_sum += t.value("wall_seconds", 0.0);
    ++st.compute_n;
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    stats[r].avg_speed = mean(speeds[r]);
    stats[r].avg_peak_speed = mean(peaks[r]);
    stats[r].avg_flight_time = mean(times[r]);
  }

  // tables.md: deterministic outcomes only, rows in file order, trials in index order.
  std::string t;
  t += fmt::format("# {}\n\n", m["title"].get<std::string>());
  t += fmt::format(
      "Campaign `{}`: {} trials in {} rows. Averages over the successful trials (as in the "
      "paper); \"paper\" columns are the LOONG paper's numbers. Compute times: timings.md.\n\n",
      m["campaign"].get<std::string>(), summary.jobs, rows.size());
  t += "| row | success | paper | avg speed [m/s] | paper | avg max speed [m/s] | paper | "
       "flight time [s] | paper | failures |\n";
  t += "|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const RowStats& st = stats[r];
    const json& p = rows[r]["paper"];
    std::string fails;
    for (const auto& [cause, n] : st.failures)
      fails += fmt::format("{}{} {}", fails.empty() ? "" : ", ", n, cause);
    if (st.results < st.jobs)
      fails += fmt::format("{}{} of {} trials missing", fails.empty() ? "" : "; ",
                           st.jobs - st.results, st.jobs);
    if (fails.empty()) fails = "–";
    t += fmt::format("| {} | {}/{} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                     rows[r]["label"].get<std::string>(), st.successes, st.results,
                     paper_success(p), num(st.avg_speed), num(opt_double(p, "avg_speed")),
                     num(st.avg_peak_speed), num(opt_double(p, "avg_peak_speed")),
                     num(st.avg_flight_time), num(opt_double(p, "avg_flight_time")), fails);
  }
  summary.tables_md = t;

  // timings.md: thread CPU time per control cycle, varies run to run (never compared).
  std::string tm;
  tm += fmt::format("# {}: compute times\n\n", m["title"].get<std::string>());
  tm +=
      "Thread CPU time per control cycle (front end + MPCC), this machine; varies from run to "
      "run and with the machine's load, so it is kept out of tables.md.\n\n";
  tm +=
      "| row | compute mean [ms] | compute p99 (worst trial) [ms] | paper [ms] | wall time of "
      "its trials [s] |\n|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const RowStats& st = stats[r];
    const std::string cm =
        st.compute_n ? fmt::format("{:.3f}", st.compute_mean_sum / st.compute_n) : "–";
    tm += fmt::format("| {} | {} | {} | {} | {:.1f} |\n", rows[r]["label"].get<std::string>(), cm,
                      st.compute_n ? fmt::format("{:.3f}", st.compute_p99_max) : "–",
                      num(opt_double(rows[r]["paper"], "compute_ms")), st.wall_sum);
  }
  summary.timings_md = tm;

  plot::write_file_atomically((out / "tables.md").string(), summary.tables_md);
  plot::write_file_atomically((out / "timings.md").string(), summary.timings_md);
  summary.written = {"tables.md", "timings.md"};

  // Charts: success and speeds per row, ours beside the paper's.
  std::vector<ChartRow> chart;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const json& p = rows[r]["paper"];
    ChartRow c;
    c.label = rows[r]["label"];
    c.success_rate = stats[r].results
                         ? std::optional<double>(100.0 * stats[r].successes / stats[r].results)
                         : std::nullopt;
    if (!p["successes"].is_null() && !p["trials"].is_null())
      c.paper_success_rate = 100.0 * p["successes"].get<double>() / p["trials"].get<double>();
    c.avg_speed = stats[r].avg_speed;
    c.avg_peak_speed = stats[r].avg_peak_speed;
    c.paper_avg_speed = opt_double(p, "avg_speed");
    c.paper_avg_peak_speed = opt_double(p, "avg_peak_speed");
    chart.push_back(c);
  }
  write_charts(out, m["title"].get<std::string>(), chart);
  summary.written.push_back("success.svg");
  summary.written.push_back("speed.svg");
  for (const RowPicture& pic : pictures) {
    write_row_picture(out, pic);
    summary.written.push_back("top_" + pic.id + ".svg");
  }
  return summary;
}

}  // namespace loong::campaign
