// A world made from a point cloud (e.g. a PCD map). Obstacle model: every point marks the
// axis-aligned voxel (cube of side `resolution`, grid aligned to multiples of the resolution)
// that contains it; the obstacle is the union of those solid cubes. This matches how the
// SUPER maps were made (surfaces sampled every 0.1 m) and makes both queries exact:
//  - ray casting walks the voxel grid with a 3-D DDA (Amanatides & Woo) and returns the
//    entry distance into the first occupied cube. To skip empty space, every voxel stores its
//    chessboard (L-infinity) distance c to the nearest occupied voxel, computed once by the
//    exact two-pass 26-neighbour chamfer transform: the (2c-1)^3 voxels around it are free, so
//    the ray may jump (c-1) voxels along its dominant axis; a second, 4x coarser copy of the
//    transform gives long jumps in open space from a cache-resident array; DDA steps are only
//    taken next to obstacles, which keeps the answer exact;
//  - distance uses a KD-tree (nanoflann) over occupied voxel centres: the nearest centre at
//    distance d bounds the answer, then every centre within d + half the cube diagonal is
//    checked with the exact point-to-cube distance.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "sim/world.hpp"

namespace loong::sim {

class PointCloudWorld final : public World {
 public:
  // Throws std::invalid_argument for a non-positive resolution, non-finite points, or a grid
  // with more than 2^31 voxels (use a coarser resolution).
  PointCloudWorld(const std::vector<Eigen::Vector3d>& points, double resolution);
  ~PointCloudWorld() override;

  double resolution() const { return res_; }
  std::size_t occupied_count() const { return centres_.size(); }
  // Centres of the occupied voxels (each the obstacle cube [c - res/2, c + res/2]^3).
  const std::vector<Eigen::Vector3d>& occupied_centres() const { return centres_; }
  Eigen::AlignedBox3d bounds() const override { return bounds_; }
  std::string describe() const override;

 protected:
  std::optional<double> raycast_unchecked(const Eigen::Vector3d& origin,
                                          const Eigen::Vector3d& direction,
                                          double max_range) const override;
  double distance_unchecked(const Eigen::Vector3d& p) const override;

 private:
  struct KdTree;
  // Bricked layout: 8 x 8 x 8 voxels (512 bytes) stored contiguously, so a ray's next voxels
  // are usually in the same few cache lines and pages whichever axis it moves along (row-major
  // order made every z step a cache and TLB miss; ray casting was memory bound).
  std::size_t index(std::size_t i, std::size_t j, std::size_t k) const {
    const std::size_t brick = ((k >> 3) * bricks_y_ + (j >> 3)) * bricks_x_ + (i >> 3);
    return (brick << 9) | ((k & 7) << 6) | ((j & 7) << 3) | (i & 7);
  }
  std::size_t coarse_index(long i, long j, long k) const {
    return std::size_t((k * coarse_n_[1] + j) * coarse_n_[0] + i);
  }
  void compute_chessboard_distance();
  static constexpr long kCoarse = 4;  // voxels per coarse cell side

  double res_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();  // corner of voxel (0, 0, 0)
  std::size_t nx_ = 0, ny_ = 0, nz_ = 0;
  std::size_t bricks_x_ = 0, bricks_y_ = 0, bricks_z_ = 0;
  // Chessboard distance (voxels) to the nearest occupied voxel, 0 = occupied, capped at 255.
  std::vector<std::uint8_t> cheb_;
  // The same transform on cells of kCoarse^3 voxels (64x smaller, stays in cache).
  long coarse_n_[3] = {0, 0, 0};
  std::vector<std::uint8_t> coarse_;
  std::vector<Eigen::Vector3d> centres_;
  Eigen::AlignedBox3d bounds_;
  std::unique_ptr<KdTree> tree_;
};

}  // namespace loong::sim
