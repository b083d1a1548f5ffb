// `loong campaign run|jobs|merge`: a campaign file's trials as `loong sim --trial-index` jobs, run
// here (in this process or on local worker processes, resuming), listed for GNU parallel or a
// Slurm array, and merged into the tables and pictures (runtime/campaign/README.md).
#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "airframe/airframe.hpp"
#include "campaign/campaign_file.hpp"
#include "campaign/campaign_results.hpp"
#include "commands.hpp"
#include "scenario/collective_floor.hpp"
#include "shipped_files.hpp"
#include "solver/mpcc_solver.hpp"

extern char** environ;

namespace loong::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct CampaignArgs {
  std::string file, out, loong;
  int workers = 1;
  bool no_merge = false, missing = false, quiet = false;
};

// A word as the shell reads it back unchanged.
std::string shell_quote(const std::string& s) {
  bool plain = !s.empty();
  for (const char c : s)
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) ||
                      std::string("_./,:=+-@").find(c) != std::string::npos);
  if (plain) return s;
  std::string q = "'";
  for (const char c : s) {
    if (c == '\'')
      q.append("'\\''");
    else
      q.push_back(c);
  }
  q.push_back('\'');
  return q;
}

std::string self_exe() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("loong") : p.string();
}

std::vector<std::string> job_argv(const json& job, const std::string& exe) {
  std::vector<std::string> argv = {exe, "sim"};
  for (const json& a : job["sim_args"]) argv.push_back(a.get<std::string>());
  return argv;
}

std::string job_command(const json& job, const std::string& exe) {
  std::string s;
  for (const std::string& a : job_argv(job, exe)) {
    if (!s.empty()) s.push_back(' ');
    s.append(shell_quote(a));
  }
  return s;
}

std::string clock_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  return s >= 3600 ? fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60)
                   : fmt::format("{}:{:02d}", s / 60, s % 60);
}

// Prepares the folder (derived airframes and configs, manifest) and returns the manifest.
json prepare(const CampaignArgs& a) {
  if (a.out.empty()) throw std::runtime_error("--out DIR is required");
  const campaign::Campaign c = campaign::load_campaign(a.file);
  const std::vector<campaign::Job> jobs =
      campaign::prepare_jobs(c, a.out, fs::absolute(default_airframe_path()));
  const json m = campaign::manifest_json(c, jobs);
  campaign::write_manifest(fs::absolute(a.out), m);
  fs::create_directories(fs::path(a.out) / "trials");
  return m;
}

bool job_done(const fs::path& out, const json& job) {
  return campaign::result_complete(out / job["result"].get<std::string>(),
                                   job["trial_index"].get<int>());
}

bool job_success(const fs::path& out, const json& job) {
  std::ifstream in(out / job["result"].get<std::string>());
  try {
    const json j = json::parse(in);
    return j["per_trial"][0].value("success", false);
  } catch (const json::exception&) {
    return false;
  }
}

// A worker process running one job's command, its output into logs/<id>.log.
pid_t spawn_job(const json& job, const std::string& exe, const fs::path& log) {
  std::vector<std::string> argv = job_argv(job, exe);
  std::vector<char*> cargv;
  for (std::string& s : argv) cargv.push_back(s.data());
  cargv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, cargv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error(fmt::format("cannot start '{}': {}", exe, strerror(rc)));
  return pid;
}

int run(const CampaignArgs& a) {
  if (a.workers < 1 || a.workers > 256) throw std::runtime_error("--workers must be in 1..256");
  const json m = prepare(a);
  const fs::path out = fs::absolute(a.out);
  fs::create_directories(out / "logs");
  const std::string exe = self_exe();
  std::vector<const json*> todo;
  int done = 0, successes = 0;
  const int total = static_cast<int>(m["jobs"].size());
  for (const json& job : m["jobs"]) {
    if (job_done(out, job)) {
      ++done;
      successes += job_success(out, job) ? 1 : 0;
    } else {
      todo.push_back(&job);
    }
  }
  const int resumed = done;
  fmt::print(stderr, "campaign {}: {} trials, {} done before, {} to run on {} worker{}\n",
             m["campaign"].get<std::string>(), total, resumed, todo.size(), a.workers,
             a.workers == 1 ? " (this process)" : "s");
  const auto t0 = std::chrono::steady_clock::now();
  int failed_to_run = 0, ran = 0;
  const auto finished = [&](const json& job, bool ok_exit) {
    ++ran;
    if (ok_exit && job_done(out, job)) {
      ++done;
      successes += job_success(out, job) ? 1 : 0;
    } else {
      ++failed_to_run;
      fmt::print(stderr, "campaign: job {} did not write its result ({})\n",
                 job["id"].get<std::string>(),
                 a.workers == 1 ? std::string("its error is above")
                                : "see logs/" + job["id"].get<std::string>() + ".log");
    }
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const int left = static_cast<int>(todo.size()) - ran;
    fmt::print(stderr, "campaign: {}/{} done, {} successes{}, elapsed {}, ETA {}\n", done, total,
               successes, failed_to_run ? fmt::format(", {} failed to run", failed_to_run) : "",
               clock_text(el), left > 0 ? clock_text(el / ran * left) : "0:00");
  };
  if (a.workers == 1) {
    for (const json* job : todo) {
      // The job's own command line, parsed and run by this process's `loong sim`.
      const int rc = run_command_line(job_argv(*job, exe));
      finished(*job, rc == 0);
    }
  } else {
    // Each airframe's solver is generated and compiled once here, into the cache the workers
    // load from, rather than by every worker that starts at the same time.
    std::vector<std::string> airframes;
    for (const json* job : todo) {
      const json& sa = job->at("sim_args");
      for (std::size_t i = 0; i + 1 < sa.size(); ++i)
        if (sa[i] == "--airframe" &&
            std::find(airframes.begin(), airframes.end(), sa[i + 1]) == airframes.end())
          airframes.push_back(sa[i + 1]);
    }
    // As `loong sim` flies them (the default runtime configuration's collective floor); a job
    // whose configuration turns the floor off compiles its own.
    for (const std::string& af : airframes)
      solver::MpccSolver::from_airframe(
          scenario::with_collective_floor(airframe::load_airframe(af)));
    std::map<pid_t, const json*> running;
    std::size_t next = 0;
    while (next < todo.size() || !running.empty()) {
      while (next < todo.size() && static_cast<int>(running.size()) < a.workers) {
        const json* job = todo[next++];
        running.emplace(
            spawn_job(*job, exe, out / "logs" / (job->at("id").get<std::string>() + ".log")), job);
      }
      int status = 0;
      const pid_t pid = ::waitpid(-1, &status, 0);
      if (pid < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error(fmt::format("waitpid: {}", strerror(errno)));
      }
      const auto it = running.find(pid);
      if (it == running.end()) continue;
      const json* job = it->second;
      running.erase(it);
      finished(*job, WIFEXITED(status) && WEXITSTATUS(status) == 0);
    }
  }
  if (!a.no_merge) {
    const campaign::MergeSummary s = campaign::merge_results(out);
    if (!a.quiet) fmt::print("{}", s.tables_md);
    fmt::print(stderr, "campaign: wrote {} in {}\n", fmt::join(s.written, ", "), out.string());
  }
  return failed_to_run == 0 ? 0 : 1;
}

int jobs(const CampaignArgs& a) {
  const json m = prepare(a);
  const fs::path out = fs::absolute(a.out);
  const std::string exe = a.loong.empty() ? self_exe() : a.loong;
  for (const json& job : m["jobs"])
    if (!a.missing || !job_done(out, job)) fmt::print("{}\n", job_command(job, exe));
  return 0;
}

int merge(const CampaignArgs& a) {
  const campaign::MergeSummary s = campaign::merge_results(fs::absolute(a.out));
  fmt::print("{}", s.tables_md);
  fmt::print(stderr, "campaign: {} of {} results; wrote {} in {}\n", s.results, s.jobs,
             fmt::join(s.written, ", "), a.out);
  if (s.results < s.jobs)
    fmt::print(stderr, "campaign: {} trials have no result yet (their rows say so)\n",
               s.jobs - s.results);
  return 0;
}

}  // namespace

void register_campaign(CLI::App& app, CommandList& commands) {
  auto args = std::make_shared<CampaignArgs>();
  CLI::App* sub = app.add_subcommand(
      "campaign", "campaigns of trials: run here, list for GNU parallel / Slurm, merge tables");
  sub->require_subcommand(1);
  CLI::App* run_cmd = sub->add_subcommand(
      "run", "run every trial without a result (resumes), then merge the tables");
  run_cmd->add_option("FILE", args->file, "campaign file (YAML)")->required();
  run_cmd->add_option("--out", args->out, "output folder (results, tables, pictures)")->required();
  run_cmd
      ->add_option("--workers", args->workers,
                   "trials at a time: 1 runs them in this process, N > 1 in N worker "
                   "processes")
      ->capture_default_str();
  run_cmd->add_flag("--no-merge", args->no_merge, "do not build the tables at the end");
  run_cmd->add_flag("--quiet", args->quiet, "do not print the table at the end");
  CLI::App* jobs_cmd = sub->add_subcommand(
      "jobs", "print one shell command per trial (GNU parallel, a Slurm array)");
  jobs_cmd->add_option("FILE", args->file, "campaign file (YAML)")->required();
  jobs_cmd->add_option("--out", args->out, "output folder the jobs write into")->required();
  jobs_cmd->add_flag("--missing", args->missing, "only the trials without a result");
  jobs_cmd->add_option("--loong", args->loong,
                       "the loong executable the commands call (default: this one)");
  CLI::App* merge_cmd =
      sub->add_subcommand("merge", "build tables.md, timings.md and the pictures from results");
  merge_cmd->add_option("DIR", args->out, "output folder of the campaign")->required();
  commands.emplace_back(sub, [args, run_cmd, jobs_cmd, merge_cmd] {
    if (run_cmd->parsed()) return run(*args);
    if (jobs_cmd->parsed()) return jobs(*args);
    if (merge_cmd->parsed()) return merge(*args);
    return 1;
  });
}

}  // namespace loong::cli
