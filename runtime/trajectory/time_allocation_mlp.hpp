// Learned time allocation (DESIGN.md: "time allocation from an MLP ... trained on time-optimal
// allocations"): a 2-hidden-layer ReLU MLP mapping
//   x = [v (3), a (3), q_1 - p, ..., q_M - p (3 each, zero padding beyond the last waypoint)]
// (current velocity, acceleration and the next M waypoints relative to the current position p,
// all rotated about z into the heading frame of the first waypoint) to y = log T_1..log T_M.
// Predicting log-durations keeps every output duration positive and makes the squared error
// relative. Padded segments are masked out of the loss.
//
// The waypoint part of x holds the segment vectors q_i - q_{i-1} (q_0 = p) in that frame.
// Inputs are standardised with per-feature mean/std fitted on the training set (stored in the
// model). Training: mini-batch Adam on the masked mean squared error, backpropagation written
// out with Eigen, in double. Inference runs in float32 on a packed copy of the weights (made
// whenever the parameters change; see packed_dense_layer.hpp): half the memory traffic of the
// double matrices and AVX2/FMA where the CPU has it. Its buffers are sized at construction, so
// predict() is allocation-free and fixed-size.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "trajectory/packed_dense_layer.hpp"
#include "trajectory/status.hpp"
#include "trajectory/waypoint_problem.hpp"

namespace loong::trajectory {

struct AdamOptions {
  double learning_rate = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-8;
  int batch_size = 64;
  double weight_decay = 0.0;  // decoupled (AdamW), per unit learning rate
};

class TimeAllocationMlp {
 public:
  // max_segments M (outputs), hidden units per layer (DESIGN.md: 512); weights He-initialised
  // from `seed`.
  TimeAllocationMlp(int max_segments, int hidden = 512, std::uint32_t seed = 1);

  int max_segments() const { return max_segments_; }
  int hidden() const { return hidden_; }
  int num_inputs() const { return 6 + 3 * max_segments_; }
  int num_outputs() const { return max_segments_; }
  int num_parameters() const;

  // Builds the feature vector; rel_waypoints: 3 x k with k <= M (k < M is zero padded).
  Status features(const Eigen::Vector3d& v, const Eigen::Vector3d& a,
                  const Eigen::Ref<const Eigen::Matrix3Xd>& rel_waypoints,
                  Eigen::Ref<Eigen::VectorXd> x) const;

  // One training column from a problem and its (e.g. Ipopt min-time) durations: features at the
  // start state (v0, a0, waypoints relative to the start position), targets log T_i, mask 1 on
  // the problem's segments and 0 on the padding. x: num_inputs, log_target and mask: M.
  Status training_sample(const WaypointProblem& problem,
                         const Eigen::Ref<const Eigen::VectorXd>& durations,
                         Eigen::Ref<Eigen::VectorXd> x, Eigen::Ref<Eigen::VectorXd> log_target,
                         Eigen::Ref<Eigen::VectorXd> mask) const;

  // Per-feature standardisation from a training input matrix (num_inputs x N).
  void fit_normalisation(const Eigen::Ref<const Eigen::MatrixXd>& inputs);
  // The standardisation x_n = (x - mean) .* inv_std, for serialisation. set_normalisation throws
  // std::invalid_argument on wrong sizes, non-finite values or inv_std <= 0.
  const Eigen::VectorXd& normalisation_mean() const { return mean_; }
  const Eigen::VectorXd& normalisation_inv_std() const { return inv_std_; }
  void set_normalisation(const Eigen::Ref<const Eigen::VectorXd>& mean,
                         const Eigen::Ref<const Eigen::VectorXd>& inv_std);

  // Durations for the first `num_segments` outputs (the rest are not computed into `durations`,
  // whose size must be num_segments <= M). Allocation-free; float32 arithmetic (log-durations
  // agree with the double forward pass of loss() to ~1e-6).
  Status predict(const Eigen::Ref<const Eigen::VectorXd>& x, int num_segments,
                 Eigen::Ref<Eigen::VectorXd> durations);

  // Masked MSE on log-durations of a batch (inputs: num_inputs x B, targets/mask: M x B), and
  // optionally its gradient w.r.t. all parameters, flattened in the order W1 b1 W2 b2 W3 b3.
  double loss(const Eigen::Ref<const Eigen::MatrixXd>& inputs,
              const Eigen::Ref<const Eigen::MatrixXd>& log_targets,
              const Eigen::Ref<const Eigen::MatrixXd>& mask, Eigen::VectorXd* gradient = nullptr);

  // One epoch of shuffled mini-batch Adam; returns the mean training loss over the batches.
  double train_epoch(const Eigen::Ref<const Eigen::MatrixXd>& inputs,
                     const Eigen::Ref<const Eigen::MatrixXd>& log_targets,
                     const Eigen::Ref<const Eigen::MatrixXd>& mask, const AdamOptions& options);

  // Flattened parameters (same order as the gradient), for tests and serialisation.
  Eigen::VectorXd parameters() const;
  void set_parameters(const Eigen::Ref<const Eigen::VectorXd>& theta);

 private:
  int max_segments_, hidden_;
  Eigen::MatrixXd w1_, w2_, w3_;
  Eigen::VectorXd b1_, b2_, b3_;
  Eigen::VectorXd mean_, inv_std_;
  // Float32 inference copy of the parameters and its buffers.
  void pack_inference();
  PackedDenseLayer layer1_, layer2_, layer3_;
  AlignedFloats xn_, h1_, h2_, out_;
  // Adam state.
  Eigen::VectorXd adam_m_, adam_v_;
  long adam_step_ = 0;
  std::uint32_t shuffle_seed_;
};

}  // namespace loong::trajectory
