#include "trajectory/time_allocation_mlp.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace loong::trajectory {

namespace {

// Durations are exp(output); clamping the log keeps a badly trained or out-of-distribution
// network from returning 0 or Inf (between ~2 ms and ~22000 s).
constexpr double kMaxLogDuration = 10.0;
constexpr double kMinLogDuration = -6.0;

// Copies a matrix block to/from the flat parameter vector at *offset and advances it.
template <typename M>
void pack(const M& m, Eigen::VectorXd* flat, Eigen::Index* offset) {
  flat->segment(*offset, m.size()) = Eigen::Map<const Eigen::VectorXd>(m.data(), m.size());
  *offset += m.size();
}
template <typename M>
void unpack(const Eigen::VectorXd& flat, M* m, Eigen::Index* offset) {
  Eigen::Map<Eigen::VectorXd>(m->data(), m->size()) = flat.segment(*offset, m->size());
  *offset += m->size();
}

}  // namespace

TimeAllocationMlp::TimeAllocationMlp(int max_segments, int hidden, std::uint32_t seed)
    : max_segments_(max_segments), hidden_(hidden), shuffle_seed_(seed) {
  if (max_segments < 1 || hidden < 1) {
    throw std::invalid_argument("TimeAllocationMlp: max_segments and hidden must be >= 1 (got " +
                                std::to_string(max_segments) + ", " + std::to_string(hidden) + ")");
  }
  const int n_in = num_inputs();
  std::mt19937 rng(seed);
  auto he = [&](int rows, int cols) {
    std::normal_distribution<double> n(0.0, std::sqrt(2.0 / cols));
    Eigen::MatrixXd w(rows, cols);
    for (Eigen::Index i = 0; i < w.size(); ++i) w.data()[i] = n(rng);
    return w;
  };
  w1_ = he(hidden, n_in);
  w2_ = he(hidden, hidden);
  w3_ = he(max_segments, hidden) * 0.1;  // small initial outputs: start near T = 1 s
  b1_.setZero(hidden);
  b2_.setZero(hidden);
  b3_.setZero(max_segments);
  mean_.setZero(n_in);
  inv_std_.setOnes(n_in);
  pack_inference();
  adam_m_.setZero(num_parameters());
  adam_v_.setZero(num_parameters());
}

int TimeAllocationMlp::num_parameters() const {
  const int n_in = num_inputs();
  return hidden_ * n_in + hidden_ + hidden_ * hidden_ + hidden_ + max_segments_ * hidden_ +
         max_segments_;
}

Status TimeAllocationMlp::features(const Eigen::Vector3d& v, const Eigen::Vector3d& a,
                                   const Eigen::Ref<const Eigen::Matrix3Xd>& rel_waypoints,
                                   Eigen::Ref<Eigen::VectorXd> x) const {
  const int k = static_cast<int>(rel_waypoints.cols());
  if (k < 1) return Status::kNoSegments;
  if (k > max_segments_) return Status::kTooManySegments;
  if (x.size() != num_inputs()) return Status::kOutOfRange;
  if (!v.allFinite() || !a.allFinite() || !rel_waypoints.allFinite()) {
    return Status::kNonFiniteInput;
  }
  // Heading frame: rotate about z so that the first waypoint lies in the x-z half-plane x >= 0.
  // Durations do not depend on the heading (gravity is along z, drag and roll/pitch rate limits
  // are symmetric in x/y), so the network need not learn that symmetry from data.
  const double hx = rel_waypoints(0, 0), hy = rel_waypoints(1, 0);
  const double hn = std::hypot(hx, hy);
  const double c = hn > 1e-9 ? hx / hn : 1.0, s = hn > 1e-9 ? hy / hn : 0.0;
  const auto put = [&](int offset, double px, double py, double pz) {
    x[offset] = c * px + s * py;
    x[offset + 1] = -s * px + c * py;
    x[offset + 2] = pz;
  };
  x.setZero();
  put(0, v.x(), v.y(), v.z());
  put(3, a.x(), a.y(), a.z());
  // Segment vectors q_i - q_{i-1} (q_0 = p) rather than cumulative positions: each duration
  // depends mostly on its own and the neighbouring segments, which the network then sees directly.
  for (int i = 0; i < k; ++i) {
    const Eigen::Vector3d d = i == 0 ? rel_waypoints.col(0).eval()
                                     : (rel_waypoints.col(i) - rel_waypoints.col(i - 1)).eval();
    put(6 + 3 * i, d.x(), d.y(), d.z());
  }
  return Status::kOk;
}

Status TimeAllocationMlp::training_sample(const WaypointProblem& problem,
                                          const Eigen::Ref<const Eigen::VectorXd>& durations,
                                          Eigen::Ref<Eigen::VectorXd> x,
                                          Eigen::Ref<Eigen::VectorXd> log_target,
                                          Eigen::Ref<Eigen::VectorXd> mask) const {
  const int k = problem.num_segments();
  if (k < 1) return Status::kNoSegments;
  if (k > max_segments_) return Status::kTooManySegments;
  if (durations.size() != k || log_target.size() != max_segments_ || mask.size() != max_segments_) {
    return Status::kOutOfRange;
  }
  if (!durations.allFinite()) return Status::kNonFiniteInput;
  if ((durations.array() <= 0.0).any()) return Status::kNonPositiveDuration;
  const Eigen::Matrix3Xd rel = problem.waypoints.rightCols(k).colwise() - problem.waypoints.col(0);
  const Status s = features(problem.v0, problem.a0, rel, x);
  if (s != Status::kOk) return s;
  log_target.setZero();
  mask.setZero();
  log_target.head(k) = durations.array().log().matrix();
  mask.head(k).setOnes();
  return Status::kOk;
}

void TimeAllocationMlp::fit_normalisation(const Eigen::Ref<const Eigen::MatrixXd>& inputs) {
  if (inputs.rows() != num_inputs() || inputs.cols() < 2) {
    throw std::invalid_argument(
        "TimeAllocationMlp::fit_normalisation: need num_inputs x N, N >= 2");
  }
  mean_ = inputs.rowwise().mean();
  const Eigen::VectorXd var =
      (inputs.colwise() - mean_).array().square().rowwise().sum() / (inputs.cols() - 1.0);
  // Constant features (e.g. always-padded slots) keep unit scale instead of dividing by zero.
  for (int i = 0; i < num_inputs(); ++i)
    inv_std_[i] = var[i] > 1e-12 ? 1.0 / std::sqrt(var[i]) : 1.0;
}

void TimeAllocationMlp::set_normalisation(const Eigen::Ref<const Eigen::VectorXd>& mean,
                                          const Eigen::Ref<const Eigen::VectorXd>& inv_std) {
  if (mean.size() != num_inputs() || inv_std.size() != num_inputs() || !mean.allFinite() ||
      !inv_std.allFinite() || (inv_std.array() <= 0.0).any()) {
    throw std::invalid_argument("TimeAllocationMlp::set_normalisation: need " +
                                std::to_string(num_inputs()) +
                                " finite means and positive inverse deviations");
  }
  mean_ = mean;
  inv_std_ = inv_std;
}

Status TimeAllocationMlp::predict(const Eigen::Ref<const Eigen::VectorXd>& x, int num_segments,
                                  Eigen::Ref<Eigen::VectorXd> durations) {
  if (x.size() != num_inputs()) return Status::kOutOfRange;
  if (num_segments < 1) return Status::kNoSegments;
  if (num_segments > max_segments_) return Status::kTooManySegments;
  if (durations.size() != num_segments) return Status::kOutOfRange;
  if (!x.allFinite()) return Status::kNonFiniteInput;
  for (int i = 0; i < num_inputs(); ++i) {
    xn_[static_cast<std::size_t>(i)] = static_cast<float>((x[i] - mean_[i]) * inv_std_[i]);
  }
  layer1_.apply(xn_.data(), h1_.data(), true);
  layer2_.apply(h1_.data(), h2_.data(), true);
  layer3_.apply(h2_.data(), out_.data(), false);
  for (int i = 0; i < num_segments; ++i) {
    const double y = out_[static_cast<std::size_t>(i)];
    durations[i] = std::exp(std::clamp(y, kMinLogDuration, kMaxLogDuration));
  }
  return Status::kOk;
}

double TimeAllocationMlp::loss(const Eigen::Ref<const Eigen::MatrixXd>& inputs,
                               const Eigen::Ref<const Eigen::MatrixXd>& log_targets,
                               const Eigen::Ref<const Eigen::MatrixXd>& mask,
                               Eigen::VectorXd* gradient) {
  if (inputs.rows() != num_inputs() || log_targets.rows() != max_segments_ ||
      mask.rows() != max_segments_ || log_targets.cols() != inputs.cols() ||
      mask.cols() != inputs.cols()) {
    throw std::invalid_argument(
        "TimeAllocationMlp::loss: inputs must be num_inputs x B, targets "
        "and mask M x B");
  }
  const double count = std::max(1.0, mask.sum());
  const Eigen::MatrixXd xn = (inputs.colwise() - mean_).array().colwise() * inv_std_.array();
  const Eigen::MatrixXd z1 = (w1_ * xn).colwise() + b1_;
  const Eigen::MatrixXd h1 = z1.cwiseMax(0.0);
  const Eigen::MatrixXd z2 = (w2_ * h1).colwise() + b2_;
  const Eigen::MatrixXd h2 = z2.cwiseMax(0.0);
  const Eigen::MatrixXd y = (w3_ * h2).colwise() + b3_;
  const Eigen::MatrixXd err = (y - log_targets).cwiseProduct(mask);
  const double value = err.squaredNorm() / count;
  if (gradient == nullptr) return value;

  const Eigen::MatrixXd dy = 2.0 * err / count;
  const Eigen::MatrixXd dw3 = dy * h2.transpose();
  const Eigen::VectorXd db3 = dy.rowwise().sum();
  const Eigen::MatrixXd dz2 =
      (w3_.transpose() * dy).cwiseProduct((z2.array() > 0.0).cast<double>().matrix());
  const Eigen::MatrixXd dw2 = dz2 * h1.transpose();
  const Eigen::VectorXd db2 = dz2.rowwise().sum();
  const Eigen::MatrixXd dz1 =
      (w2_.transpose() * dz2).cwiseProduct((z1.array() > 0.0).cast<double>().matrix());
  const Eigen::MatrixXd dw1 = dz1 * xn.transpose();
  const Eigen::VectorXd db1 = dz1.rowwise().sum();
  gradient->resize(num_parameters());
  Eigen::Index off = 0;
  pack(dw1, gradient, &off);
  pack(db1, gradient, &off);
  pack(dw2, gradient, &off);
  pack(db2, gradient, &off);
  pack(dw3, gradient, &off);
  pack(db3, gradient, &off);
  return value;
}

Eigen::VectorXd TimeAllocationMlp::parameters() const {
  Eigen::VectorXd theta(num_parameters());
  Eigen::Index off = 0;
  pack(w1_, &theta, &off);
  pack(b1_, &theta, &off);
  pack(w2_, &theta, &off);
  pack(b2_, &theta, &off);
  pack(w3_, &theta, &off);
  pack(b3_, &theta, &off);
  return theta;
}

void TimeAllocationMlp::set_parameters(const Eigen::Ref<const Eigen::VectorXd>& theta) {
  if (theta.size() != num_parameters() || !theta.allFinite()) {
    throw std::invalid_argument("TimeAllocationMlp::set_parameters: need " +
                                std::to_string(num_parameters()) + " finite values");
  }
  const Eigen::VectorXd flat = theta;
  Eigen::Index off = 0;
  unpack(flat, &w1_, &off);
  unpack(flat, &b1_, &off);
  unpack(flat, &w2_, &off);
  unpack(flat, &b2_, &off);
  unpack(flat, &w3_, &off);
  unpack(flat, &b3_, &off);
  pack_inference();
}

void TimeAllocationMlp::pack_inference() {
  layer1_.pack(w1_, b1_);
  layer2_.pack(w2_, b2_);
  layer3_.pack(w3_, b3_);
  xn_.assign(static_cast<std::size_t>(num_inputs()), 0.0f);
  h1_.assign(static_cast<std::size_t>(layer1_.padded_rows()), 0.0f);
  h2_.assign(static_cast<std::size_t>(layer2_.padded_rows()), 0.0f);
  out_.assign(static_cast<std::size_t>(layer3_.padded_rows()), 0.0f);
}

double TimeAllocationMlp::train_epoch(const Eigen::Ref<const Eigen::MatrixXd>& inputs,
                                      const Eigen::Ref<const Eigen::MatrixXd>& log_targets,
                                      const Eigen::Ref<const Eigen::MatrixXd>& mask,
                                      const AdamOptions& options) {
  const Eigen::Index n = inputs.cols();
  if (n < 1 || options.batch_size < 1 || !(options.learning_rate > 0.0)) {
    throw std::invalid_argument(
        "TimeAllocationMlp::train_epoch: need samples, batch_size >= 1 "
        "and learning_rate > 0");
  }
  std::vector<Eigen::Index> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 rng(shuffle_seed_++);
  std::shuffle(order.begin(), order.end(), rng);

  double total = 0.0;
  int batches = 0;
  Eigen::VectorXd grad;
  for (Eigen::Index start = 0; start < n; start += options.batch_size) {
    const Eigen::Index b = std::min<Eigen::Index>(options.batch_size, n - start);
    Eigen::MatrixXd xb(inputs.rows(), b), yb(log_targets.rows(), b), mb(mask.rows(), b);
    for (Eigen::Index k = 0; k < b; ++k) {
      xb.col(k) = inputs.col(order[start + k]);
      yb.col(k) = log_targets.col(order[start + k]);
      mb.col(k) = mask.col(order[start + k]);
    }
    total += loss(xb, yb, mb, &grad);
    ++batches;
    // Adam (Kingma & Ba 2015) with bias-corrected moments.
    ++adam_step_;
    adam_m_ = options.beta1 * adam_m_ + (1.0 - options.beta1) * grad;
    adam_v_ = options.beta2 * adam_v_ + (1.0 - options.beta2) * grad.cwiseAbs2();
    const double c1 = 1.0 - std::pow(options.beta1, static_cast<double>(adam_step_));
    const double c2 = 1.0 - std::pow(options.beta2, static_cast<double>(adam_step_));
    const Eigen::VectorXd theta = parameters();
    // Decoupled weight decay (AdamW, Loshchilov & Hutter 2019) against over-fitting small sets.
    const Eigen::VectorXd step =
        options.learning_rate *
        ((adam_m_ / c1).array() / ((adam_v_ / c2).array().sqrt() + options.epsilon) +
         options.weight_decay * theta.array())
            .matrix();
    set_parameters(theta - step);
  }
  return total / batches;
}

}  // namespace loong::trajectory
