#pragma once
// CIRI-style convex corridor from a line seed (configuration-space iterative regional inflation,
// Ren et al. 2025, as used by the LOONG front end), working directly on raw obstacle points.
//
// Each round takes an ellipsoid E (round 0: a thin ellipsoid along the seed) and builds a
// polytope: the bounding box, plus, repeatedly for the obstacle point nearest to E in E's metric
// that no face separates yet, the plane tangent to the scaled E through that point, pushed back
// towards E by the robot radius r. If that plane would cut the seed segment, the plane normal to
// (point - nearest seed point) is used instead; it exists whenever the seed is r-clear. Then E
// becomes the max-volume inscribed ellipsoid of the polytope, and rounds repeat while its volume
// grows by more than `min_volume_gain`.
//
// Guarantee (checked by the tests): for the returned face set F and every input point o,
//   max_{i in F} (a_i^T o - b_i) >= r     (|a_i| = 1),
// i.e. some face keeps the whole ball B(o, r) outside the polytope's interior; and both seed end
// points (hence the seed segment) satisfy every face. This holds for `full` and for `mpcc`.
#include <Eigen/Core>

#include <span>
#include <vector>

#include "corridor/face_selection.hpp"
#include "corridor/mvie.hpp"
#include "corridor/polytope.hpp"

namespace loong::corridor {

enum class CorridorStatus {
  kOk,
  kNoObstacles,        // no point is near the box: the corridor is the bounding box (usable)
  kSeedInObstacle,     // a point lies closer than r to the seed segment: no safe corridor exists
  kSeedOutsideBounds,  // a seed end point lies outside the bounding box
  kNotCertified,       // the MPCC face budget could not keep every point certified (mpcc empty)
  kInvalidInput        // non-finite data, empty box, negative radius, max_faces < 1
};

const char* to_string(CorridorStatus s);

// Usable result: kOk and kNoObstacles.
inline bool usable(CorridorStatus s) {
  return s == CorridorStatus::kOk || s == CorridorStatus::kNoObstacles;
}

struct CorridorOptions {
  double robot_radius = 0.2;
  int max_rounds = 3;
  double min_volume_gain = 0.02;  // relative MVIE volume growth below which inflation stops
  double seed_radius = 0.05;      // cross-section semi-axis of the round-0 ellipsoid (m)
  int max_faces = 32;             // face budget of the MPCC corridor rows
  // The inscribed ellipsoid only steers the next round's planes: a loose solve is enough
  // (measured on the SUPER map: 1e-3 gap loses < 0.1 % volume against 1e-8; 1e-2 another 0.1 %
  // of the final ellipsoid, `bench_corridor "" 2.5 10`: 62.75 vs 62.80 m^3, with 68 instead of 87
  // Newton steps per corridor).
  MvieOptions mvie{.gap_tolerance = 1e-2,
                   .centering_tolerance = 1e-4,
                   .max_newton_steps = 100,
                   .t_growth = 100.0};
};

struct Corridor {
  CorridorStatus status = CorridorStatus::kInvalidInput;
  Polytope full;        // every face the construction produced (box faces first)
  Polytope mpcc;        // at most max_faces faces, certified like `full`
  Ellipsoid ellipsoid;  // max-volume inscribed ellipsoid of `full`
  int rounds = 0;
  int mvie_newton_steps = 0;  // summed over rounds (diagnostics)
};

class CorridorBuilder {
 public:
  // Builds the corridor of the seed segment seed_a -> seed_b inside the box [box_lo, box_hi].
  // Never throws on bad data: the status says what is wrong.
  CorridorStatus build(const Eigen::Vector3d& seed_a, const Eigen::Vector3d& seed_b,
                       std::span<const Eigen::Vector3d> points, const Eigen::Vector3d& box_lo,
                       const Eigen::Vector3d& box_hi, const CorridorOptions& options,
                       Corridor& out);

 private:
  // One inflation round around ellipsoid (L, d): fills poly_ and owner_ for every point.
  void separate_points(std::span<const Eigen::Vector3d> points, const Eigen::Matrix3d& L,
                       const Eigen::Vector3d& d);

  Eigen::Vector3d s0_, s1_;  // seed end points
  Eigen::Vector3d lo_, hi_;
  double r_ = 0.0;

  std::vector<int> relevant_;  // points not already separated by the box
  // Per round: relevant points no face separates yet (input index, coordinates, metric distance^2
  // to the current ellipsoid), compacted as faces are added.
  std::vector<int> active_;
  std::vector<double> px_, py_, pz_, dist2_;
  std::vector<int> owner_;  // face of poly_ that separates each input point
  std::vector<int> best_owner_;
  Polytope poly_;
  MvieSolver mvie_;
  FaceSelector selector_;
};

}  // namespace loong::corridor
