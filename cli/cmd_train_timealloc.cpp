// `loong train-timealloc`: makes the data set of the learned time allocation (random front-end
// waypoint problems solved by the Ipopt minimum-time allocation), holds out 10 % as a test set,
// trains the MLP with Adam and writes the weights plus a JSON and a Markdown summary
// (<out without extension>.summary.json / .summary.md).
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "jit/compile_cache.hpp"
#include "plot/atomic_file.hpp"
#include "trajectory/time_allocation_dataset.hpp"
#include "trajectory/time_allocation_dataset_io.hpp"
#include "trajectory/time_allocation_weights.hpp"

namespace loong::cli {

namespace {

struct TrainArgs {
  int samples = 3000;
  unsigned seed = 1;
  int epochs = 150;
  int hidden = 512;
  int max_segments = 12;
  int batch = 64;
  double learning_rate = 1e-3;
  double tolerance = 1e-5;
  double weight_decay = 1e-4;
  std::string out, dataset;
};

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Data set cache: trajectory/time_allocation_dataset_io.hpp (written sample by sample while
// solving, so an interrupted run keeps its solves; the first N samples of a seed are the same for
// every --samples >= N).
std::vector<trajectory::TimeAllocationSample> read_dataset(const std::string& path,
                                                           std::size_t limit) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("--dataset '" + path + "': cannot open");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return trajectory::parse_time_allocation_dataset(text, path, limit);
}

nlohmann::json summary_json(const trajectory::ComparisonSummary& s) {
  return {{"problems", s.problems},
          {"failed", s.failed},
          {"mean_time_ratio", s.mean_time_ratio},
          {"median_time_ratio", s.median_time_ratio},
          {"mean_thrust_violation", s.mean_thrust_violation},
          {"median_thrust_violation", s.median_thrust_violation},
          {"max_thrust_violation", s.max_thrust_violation},
          {"fraction_thrust_over_5pct", s.fraction_thrust_over_5pct}};
}

int run_train(const TrainArgs& a) {
  if (a.samples < 20) throw std::runtime_error("--samples must be at least 20");
  if (a.epochs < 1) throw std::runtime_error("--epochs must be at least 1");
  if (a.hidden < 1) throw std::runtime_error("--hidden must be at least 1");
  if (a.max_segments < 1) throw std::runtime_error("--max-segments must be at least 1");
  if (!(a.learning_rate > 0.0)) throw std::runtime_error("--lr must be positive");
  if (!(a.tolerance > 0.0)) throw std::runtime_error("--tolerance must be positive");

  // The limits the network learns: DESIGN.md defaults (33 m/s^2, body rates 10/10/0.3 rad/s).
  const trajectory::SampledLimits limits(trajectory::DynamicLimits{}, trajectory::FlatnessMap());
  trajectory::MinTimeOptions ipopt;
  ipopt.tolerance = a.tolerance;
  const trajectory::MinTimeAllocator allocator(limits, ipopt);
  trajectory::ProblemDistribution dist;
  dist.max_segments = a.max_segments;

  std::vector<trajectory::TimeAllocationSample> data;
  trajectory::DatasetStats stats;
  if (!a.dataset.empty() && std::filesystem::exists(a.dataset)) {
    data = read_dataset(a.dataset, static_cast<std::size_t>(a.samples));
    fmt::print("read {} samples from {}\n", data.size(), a.dataset);
    if (static_cast<int>(data.size()) < a.samples)
      throw std::runtime_error("--dataset '" + a.dataset + "' holds only " +
                               std::to_string(data.size()) + " samples, --samples asks for " +
                               std::to_string(a.samples));
  } else {
    // Written as it is solved (under a unique temporary name, renamed when complete: a reader
    // never sees a partial data set under the real name).
    std::ofstream cache;
    const std::filesystem::path cache_tmp =
        a.dataset.empty() ? std::filesystem::path() : jit::unique_temp_path(a.dataset);
    if (!a.dataset.empty()) {
      cache.open(cache_tmp);
      if (!cache) throw std::runtime_error("--dataset: cannot write '" + a.dataset + "'");
      cache << trajectory::kDatasetHeader << "\n";
    }
    fmt::print("solving {} min-time problems with Ipopt (seed {})...\n", a.samples, a.seed);
    data = trajectory::make_time_allocation_dataset(
        dist, allocator, limits, a.samples, a.seed, &stats,
        [&](const trajectory::TimeAllocationSample& s, int i, int n) {
          if (cache.is_open()) trajectory::write_dataset_sample(cache, s);
          if (i % 50 == 0 || i == n) fmt::print("  {} / {}\n", i, n);
          std::fflush(stdout);
        });
    if (cache.is_open()) {
      cache.close();
      if (!cache) throw std::runtime_error("--dataset: write to '" + a.dataset + "' failed");
      std::filesystem::rename(cache_tmp, a.dataset);
    }
    fmt::print("{} solved of {} attempted, {:.1f} s CPU\n", stats.solved, stats.attempted,
               stats.cpu_seconds);
  }
  if (data.size() < 20) throw std::runtime_error("fewer than 20 solved problems");

  // Held-out test set: the last 10 % (samples are i.i.d., so the tail is a random split); of the
  // rest, the last 10 % is the validation set that picks the epoch (early stopping).
  const std::size_t n_test = std::max<std::size_t>(1, data.size() / 10);
  const std::size_t n_val = std::max<std::size_t>(1, (data.size() - n_test) / 10);
  const auto test_begin = data.end() - static_cast<std::ptrdiff_t>(n_test);
  const auto val_begin = test_begin - static_cast<std::ptrdiff_t>(n_val);
  std::vector<trajectory::TimeAllocationSample> train(data.begin(), val_begin);
  const std::vector<trajectory::TimeAllocationSample> val(val_begin, test_begin);
  const std::vector<trajectory::TimeAllocationSample> test(test_begin, data.end());
  // Mirror augmentation: reflecting y maps a problem to one with the same minimum-time durations
  // (drag and the roll/pitch rate limits are symmetric), doubling the training set for free.
  const std::size_t n_orig = train.size();
  for (std::size_t i = 0; i < n_orig; ++i) {
    trajectory::TimeAllocationSample m = train[i];
    m.problem.waypoints.row(1) *= -1.0;
    m.problem.v0.y() = -m.problem.v0.y();
    m.problem.a0.y() = -m.problem.a0.y();
    train.push_back(std::move(m));
  }

  trajectory::TimeAllocationMlp net(a.max_segments, a.hidden, a.seed);
  Eigen::MatrixXd x, y, mask, xv, yv, mv, xt, yt, mt;
  trajectory::dataset_matrices(net, train, &x, &y, &mask);
  trajectory::dataset_matrices(net, val, &xv, &yv, &mv);
  trajectory::dataset_matrices(net, test, &xt, &yt, &mt);
  net.fit_normalisation(x);

  const double t0 = cpu_seconds();
  trajectory::AdamOptions opt;
  opt.batch_size = a.batch;
  opt.weight_decay = a.weight_decay;
  double train_loss = 0.0;
  double best_val = std::numeric_limits<double>::infinity();
  int best_epoch = 0;
  Eigen::VectorXd best = net.parameters();
  for (int e = 0; e < a.epochs; ++e) {
    // Cosine decay to 5 % of the initial rate: large steps early, fine convergence at the end.
    const double phase = static_cast<double>(e) / a.epochs;
    opt.learning_rate = a.learning_rate * (0.05 + 0.95 * 0.5 * (1.0 + std::cos(M_PI * phase)));
    train_loss = net.train_epoch(x, y, mask, opt);
    const double v = net.loss(xv, yv, mv);
    if (v < best_val) {
      best_val = v;
      best_epoch = e + 1;
      best = net.parameters();
    }
    if ((e + 1) % 10 == 0 || e + 1 == a.epochs) {
      fmt::print("epoch {:4d}  train {:.5f}  validation {:.5f}\n", e + 1, train_loss, v);
      std::fflush(stdout);
    }
  }
  net.set_parameters(best);
  fmt::print("best validation loss {:.5f} at epoch {}\n", best_val, best_epoch);
  const double train_cpu = cpu_seconds() - t0;
  train_loss = net.loss(x, y, mask);
  const double test_loss = net.loss(xt, yt, mt);
  {
    const std::filesystem::path tmp = jit::unique_temp_path(a.out);
    save_time_allocation_weights(net, tmp.string());
    std::filesystem::rename(tmp, a.out);
  }

  // Evaluate the weights as shipped (float32), not the in-memory doubles.
  trajectory::TimeAllocationMlp shipped = trajectory::load_time_allocation_weights(a.out);
  const trajectory::ComparisonSummary cmp = trajectory::summarise_comparison(shipped, test, limits);
  fmt::print("train loss {:.5f}, test loss {:.5f} (MSE of log T)\n", train_loss, test_loss);
  fmt::print(
      "test ({} problems): total time / optimum mean {:.4f} median {:.4f}; thrust violation "
      "mean {:.4f} median {:.4f} max {:.4f}, {:.1f} % over 5 %\n",
      cmp.problems, cmp.mean_time_ratio, cmp.median_time_ratio, cmp.mean_thrust_violation,
      cmp.median_thrust_violation, cmp.max_thrust_violation, 100.0 * cmp.fraction_thrust_over_5pct);

  nlohmann::json j = {{"samples", data.size()},
                      {"train_samples", train.size()},
                      {"test_samples", test.size()},
                      {"seed", a.seed},
                      {"epochs", a.epochs},
                      {"hidden", a.hidden},
                      {"max_segments", a.max_segments},
                      {"batch", a.batch},
                      {"learning_rate", a.learning_rate},
                      {"ipopt_tolerance", a.tolerance},
                      {"weight_decay", a.weight_decay},
                      {"validation_samples", val.size()},
                      {"best_epoch", best_epoch},
                      {"validation_loss", best_val},
                      {"ipopt_attempted", stats.attempted},
                      {"ipopt_cpu_s", stats.cpu_seconds},
                      {"training_cpu_s", train_cpu},
                      {"train_loss", train_loss},
                      {"test_loss", test_loss},
                      {"test", summary_json(cmp)}};
  std::filesystem::path base(a.out);
  base.replace_extension();
  plot::write_file_atomically(base.string() + ".summary.json", j.dump(2) + "\n");
  plot::write_file_atomically(base.string() + ".summary.md", fmt::format(
      "# Time-allocation MLP training summary\n\n"
      "| quantity | value |\n|---|---|\n"
      "| samples (train incl. mirrored / validation / test) | {} / {} / {} |\n| network | {} "
      "inputs, 2 x {} ReLU, {} outputs |\n"
      "| epochs (best), batch, initial lr, weight decay | {} ({}), {}, {}, {} |\n| Ipopt CPU [s] "
      "(attempted) | {:.1f} ({}) |\n"
      "| training CPU [s] | {:.1f} |\n| train / test loss (MSE of log T) | {:.5f} / {:.5f} |\n"
      "| test total time / optimum, mean (median) | {:.4f} ({:.4f}) |\n"
      "| test thrust violation, mean (median, max) | {:.4f} ({:.4f}, {:.4f}) |\n"
      "| test problems over 5 % thrust | {:.1f} % |\n",
      train.size(), val.size(), test.size(), net.num_inputs(), a.hidden, a.max_segments, a.epochs,
      best_epoch, a.batch, a.learning_rate, a.weight_decay, stats.cpu_seconds, stats.attempted,
      train_cpu, train_loss, test_loss, cmp.mean_time_ratio, cmp.median_time_ratio,
      cmp.mean_thrust_violation, cmp.median_thrust_violation, cmp.max_thrust_violation,
      100.0 * cmp.fraction_thrust_over_5pct));
  return 0;
}

}  // namespace

void register_train_timealloc(CLI::App& app, CommandList& commands) {
  auto a = std::make_shared<TrainArgs>();
  CLI::App* sub = app.add_subcommand(
      "train-timealloc", "make the min-time data set (Ipopt) and train the time-allocation MLP");
  sub->add_option("--samples", a->samples, "solved problems (10 % held out)")
      ->capture_default_str();
  sub->add_option("--seed", a->seed, "seed of problems, weights and shuffling")
      ->capture_default_str();
  sub->add_option("--epochs", a->epochs, "Adam epochs")->capture_default_str();
  sub->add_option("--hidden", a->hidden, "units per hidden layer")->capture_default_str();
  sub->add_option("--max-segments", a->max_segments, "network outputs M")->capture_default_str();
  sub->add_option("--batch", a->batch, "mini-batch size")->capture_default_str();
  sub->add_option("--lr", a->learning_rate, "initial Adam learning rate")->capture_default_str();
  // 1e-5 (normalised constraints) halves the Ipopt time against 1e-7; the returned durations
  // are scaled to be feasible at every sample either way.
  sub->add_option("--tolerance", a->tolerance, "Ipopt tolerance of the data set solves")
      ->capture_default_str();
  sub->add_option("--weight-decay", a->weight_decay, "decoupled (AdamW) weight decay")
      ->capture_default_str();
  sub->add_option("--dataset", a->dataset,
                  "data set cache: read if the file exists, else written after solving");
  sub->add_option("--out", a->out, "weights file to write")->required();
  commands.emplace_back(sub, [a] { return run_train(*a); });
}

}  // namespace loong::cli
