// Where the LiDAR has looked: a coarse grid of cells that some ray has crossed on its way to a
// return. The planning front end treats unsensed space as free (its map holds only returns), so
// its corridors and paths reach into space no ray has seen: behind obstacles, and straight ahead
// while the vehicle is pitched more than the Mid-360's 52 degree upper field-of-view edge (any
// acceleration above 12.7 m/s^2; measured on the SUPER map: an occluded pillar at y = -18 m was
// never in the map, the vehicle hit it at 31 m/s with the corridor intact). The reference source
// limits the path the MPCC may use to the part that lies in observed cells, so the controller's
// terminal braking stops before space it has not seen.
//
// Rays without a return are free up to the sensor's range (nothing was there to return): the
// caller traces them with add_segment (the frame holds only returns; the reference source
// rebuilds the frame's ray pattern from the LiDAR model).
// Each ray marks exactly the cells it crosses (exact Amanatides-Woo traversal of the part inside
// the grid; a ray that only clips a corner marks the cell: the grid is an observation record,
// not a free-space certificate; obstacles in seen space are the corridor's business). All memory is
// allocated by reset(); add_rays() and observed() do not allocate.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

namespace loong::scenario {

class ObservedSpace {
 public:
  // Grid over the box [lo, hi] with cubic cells of edge `cell`. Throws std::invalid_argument for
  // a non-finite or empty box, a non-positive cell, or more than 2^27 cells. Clears all marks.
  void reset(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double cell);

  // Marks the cells crossed by the rays origin -> points[i] for every `stride`-th point, up to
  // `keep_out` before each return (the return's own surface is not free space).
  void add_rays(const Eigen::Vector3d& origin, std::span<const Eigen::Vector3d> points,
                int stride = 1, double keep_out = 0.0);

  // Marks the cells crossed by the segment a -> b.
  void add_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

  // True when p lies in a marked cell (false outside the grid).
  bool observed(const Eigen::Vector3d& p) const;
  double cell() const { return cell_; }
  std::size_t marked() const { return marked_; }

 private:
  bool index_of(const Eigen::Vector3d& p, std::size_t& i) const;
  Eigen::Vector3d lo_ = Eigen::Vector3d::Zero();
  Eigen::Vector3i n_ = Eigen::Vector3i::Zero();
  double cell_ = 1.0;
  std::vector<std::uint8_t> seen_;
  std::size_t marked_ = 0;
};

}  // namespace loong::scenario
