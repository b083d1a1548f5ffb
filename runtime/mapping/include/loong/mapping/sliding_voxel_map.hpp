#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "loong/mapping/huge_page_allocator.hpp"
#include "loong/mapping/local_map_config.hpp"

namespace loong::mapping {

using Voxel = Eigen::Vector3i;  // global integer voxel coordinates: floor(p / resolution)

// Outcome of one insert() call. Points outside the window or non-finite are not errors of the
// sensor pipeline, so they are counted and skipped instead of throwing.
struct InsertStats {
  std::size_t inserted = 0;        // finite points inside the window (new or already occupied)
  std::size_t new_voxels = 0;      // voxels that became occupied by this call
  std::size_t outside_window = 0;  // finite points outside the window, ignored
  std::size_t non_finite = 0;      // NaN / Inf points, dropped
};

// Occupancy grid of a fixed-size window that slides with the vehicle.
//
// Storage is a 3-D ring buffer: global voxel g lives at (g mod n) on each axis, so moving the
// window never copies cells; only the slabs that leave the window are cleared. Each voxel keeps
// - occupied flag,
// - an inflated bit = some occupied voxel of the window has its centre within inflation_radius
//   of this voxel's centre (blocked for search). A bitset (1.2 MB for the default window, not 19
//   MB of per-voxel counters) keeps the dilation of a new voxel to ~50 word ORs and the A* /
//   line-of-sight probes in cache; when voxels leave the window, the bits within reach of them
//   are recomputed from the occupancy instead of being counted down;
// - one raw point (the first or the latest one that fell into the voxel, see
//   LocalMapConfig::keep_first_point), quantised to 1/256 of the voxel
//   edge (error <= resolution/512 per axis, always inside its voxel), for the corridor
//   generator: 3 bytes instead of 12 keeps a 9.6M-voxel window at ~31 MB (with both bitsets).
// All memory is allocated in the constructor; insert/recenter/queries never allocate.
class SlidingVoxelMap {
 public:
  // Window centred on `centre`. Throws std::invalid_argument on a bad config or centre.
  explicit SlidingVoxelMap(const LocalMapConfig& config,
                           const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());

  // Slides the window so that it is centred on `centre` (to the voxel). Voxels that leave are
  // forgotten; voxels that stay keep their state. Throws std::invalid_argument on a non-finite
  // or absurdly large centre.
  void recenter(const Eigen::Vector3d& centre);

  // Inserts world-frame points. Never throws; see InsertStats.
  InsertStats insert(std::span<const Eigen::Vector3d> points);

  // Staged insertion, to spread a large frame over several cycles: stage() first inserts what
  // is still staged from before, then keeps the frame's points near the current window (the
  // ones insert() would not reject at once; a sequential copy, no map access) for
  // insertStaged(), which inserts the next `max_points` of them in their order (the
  // window as it is then). Inserting a frame in chunks gives the map, stored points included,
  // that one insert() gives (for a window that does not move in between); each chunk advances
  // changeStamp(). A frame beyond staging_capacity is inserted at once. Never allocates.
  InsertStats stage(std::span<const Eigen::Vector3d> points);
  InsertStats insertStaged(std::size_t max_points);
  std::size_t stagedCount() const { return staged_.size() - staged_next_; }

  // Empties the window (keeps its position).
  void clear();

  // --- geometry -------------------------------------------------------------------------------
  double resolution() const { return resolution_; }
  const Eigen::Vector3i& dims() const { return dims_; }                // voxels per axis
  const Voxel& windowOrigin() const { return origin_; }                // lowest voxel of the window
  Voxel windowMax() const { return origin_ + dims_ - Voxel::Ones(); }  // highest voxel
  Eigen::Vector3d windowMinCorner() const { return origin_.cast<double>() * resolution_; }
  Eigen::Vector3d windowMaxCorner() const { return (origin_ + dims_).cast<double>() * resolution_; }
  // Voxel containing p, or false when p is non-finite or outside the window.
  bool voxelOf(const Eigen::Vector3d& p, Voxel& v) const;
  Eigen::Vector3d voxelCentre(const Voxel& v) const {
    return (v.cast<double>() + Eigen::Vector3d::Constant(0.5)) * resolution_;
  }
  bool inWindow(const Voxel& v) const {
    return (v.array() >= origin_.array()).all() && (v.array() < (origin_ + dims_).array()).all();
  }
  // Dense index of an in-window voxel relative to the window origin (x fastest); unique within
  // the current window, used by A* as a hash key.
  std::int32_t windowKey(const Voxel& v) const {
    const Voxel l = v - origin_;
    return l.x() + dims_.x() * (l.y() + dims_.y() * l.z());
  }

  // --- queries (voxels outside the window are free / not occupied) -----------------------------
  bool occupied(const Voxel& v) const { return inWindow(v) && occupiedBit(storageIndex(v)); }
  bool inflated(const Voxel& v) const { return inWindow(v) && inflatedBit(storageIndex(v)); }
  // The 3x3x3 neighbourhood of v for A*: bit (dx+1) + 3 (dy+1) + 9 (dz+1) is set when voxel
  // v + (dx, dy, dz) is inflated or lies outside the box [box_lo, box_hi] or the window. One
  // residue per axis and offset instead of a full index per neighbour.
  std::uint32_t blockedNeighbours(const Voxel& v, const Voxel& box_lo, const Voxel& box_hi) const;
  bool occupiedAt(const Eigen::Vector3d& p) const;
  bool inflatedAt(const Eigen::Vector3d& p) const;
  // Number of occupied window voxels whose inflation sphere covers v (0 outside the window);
  // counted on demand from the occupancy, for tests and diagnostics (inflated(v) == count > 0).
  std::uint16_t inflationCount(const Voxel& v) const;
  // The raw point kept for an occupied voxel (voxel centre if not occupied).
  Eigen::Vector3d storedPoint(const Voxel& v) const;

  // Clears `out` and appends every stored point that lies inside the axis-aligned box [lo, hi]
  // (only voxels of the box clipped to the window are visited). Returns the number. Does not
  // allocate when out.capacity() suffices. Throws std::invalid_argument on a non-finite box.
  std::size_t queryBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                       std::vector<Eigen::Vector3d>& out) const;

  // --- change tracking ------------------------------------------------------------------------
  // Every insert() call advances the stamp; blocks of 8^3 voxels remember the stamp of the last
  // call that made one of their voxels occupied or moved its stored point. A result computed
  // from the points of a box at stamp S (e.g. a corridor certificate) still holds while
  // changedSince(box, S) is false: forgetting voxels only removes points.
  std::uint32_t changeStamp() const { return change_stamp_; }
  // True when some voxel in the box [lo, hi] (clipped to the window) may have gained or moved a
  // point after `stamp` (conservative: whole blocks). Throws std::invalid_argument on a
  // non-finite box.
  bool changedSince(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                    std::uint32_t stamp) const;
  // Clears `out` and appends the stored points inside the box [lo, hi] that lie in a block
  // changed after `stamp` (a superset of the points that appeared or moved since then); visits
  // only those blocks, x-runs of changed blocks at a time. Re-checking a certificate computed at
  // `stamp` against these points is the same as re-checking it against queryBox(lo, hi).
  // Returns the number. Throws std::invalid_argument on a non-finite box.
  std::size_t queryChangedSince(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                std::uint32_t stamp, std::vector<Eigen::Vector3d>& out) const;

  std::size_t occupiedCount() const { return occupied_count_; }
  // Cumulative counters since construction (sum of all InsertStats).
  const InsertStats& totals() const { return totals_; }
  // Neighbour offsets (in voxels) covered by inflation, including (0,0,0).
  std::span<const Voxel> inflationOffsets() const { return inflation_offsets_; }

 private:
  // Ring-buffer slot of an in-window voxel (callers check inWindow first). Uses the origin's
  // residue per axis, so the hot path is a compare instead of an integer division.
  std::size_t storageIndex(const Voxel& v) const {
    std::size_t s[3];
    for (int a = 0; a < 3; ++a) {
      int m = v[a] - origin_[a] + origin_mod_[a];
      if (m >= dims_[a]) m -= dims_[a];
      s[a] = static_cast<std::size_t>(m);
    }
    return s[0] + sx_ * (s[1] + sy_ * s[2]);
  }
  void setOrigin(const Voxel& origin);
  Voxel originFor(const Eigen::Vector3d& centre) const;
  void markOccupied(const Voxel& v, std::size_t s, const Eigen::Vector3d& p);
  void setBit(std::size_t s) { occupied_bits_[s >> 6] |= std::uint64_t{1} << (s & 63); }
  void clearBit(std::size_t s) { occupied_bits_[s >> 6] &= ~(std::uint64_t{1} << (s & 63)); }
  bool occupiedBit(std::size_t s) const { return (occupied_bits_[s >> 6] >> (s & 63)) & 1; }
  bool inflatedBit(std::size_t s) const { return (inflated_bits_[s >> 6] >> (s & 63)) & 1; }
  // Ring-buffer residue of global voxel coordinate g on `axis` (g inside the window).
  int residue(int axis, int g) const {
    const int m = g - origin_[axis] + origin_mod_[axis];
    return m >= dims_[axis] ? m - dims_[axis] : m;
  }
  // Sets the inflated bit of every voxel of v's inflation sphere that lies in the global voxel
  // box [lo, hi) (inside the window), one x-run of the sphere at a time.
  void dilate(const Voxel& v, const Voxel& lo, const Voxel& hi);
  // Recomputes the inflated bits of the window voxels whose coordinate on `axis` is in [lo, hi)
  // from the occupied voxels within reach.
  void recomputeInflation(int axis, int lo, int hi);
  // Calls f(voxel, storage index) for every occupied voxel in the global box [lo, hi] (inclusive,
  // clipped to the window), scanning the occupancy bitset 64 voxels per word.
  template <class F>
  void forEachOccupiedInBox(Voxel lo, Voxel hi, F&& f) const;
  // Per axis, the residue intervals (one, or two across the ring wrap) of the box [lo, hi]
  // clipped to the window, with the global coordinate of each interval's first residue.
  struct ResidueIntervals {
    int count[3];
    int first[3][2], last[3][2], global[3][2];  // [axis][interval]: residues, global coordinate
  };
  bool residueIntervals(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                        ResidueIntervals& out) const;
  // True if block (bx, by, bz) (block coordinates of the storage) changed after `stamp`.
  bool blockChangedSince(int bx, int by, int bz, std::uint32_t stamp) const;
  // Appends the stored points of voxel box [vlo, vhi] that lie inside [lo, hi].
  void appendPointsInBox(const Voxel& vlo, const Voxel& vhi, const Eigen::Vector3d& lo,
                         const Eigen::Vector3d& hi, std::vector<Eigen::Vector3d>& out) const;
  // Moves the origin along one axis by `shift` voxels, keeping the state of surviving voxels.
  void shiftAxis(int axis, int shift);
  // Calls f(voxel) for every voxel of the window whose coordinate on `axis` is in [lo, hi).

  double resolution_;
  bool keep_first_point_ = true;  // LocalMapConfig::keep_first_point
  Eigen::Vector3i dims_;
  std::size_t sx_, sy_;
  Voxel origin_;
  Voxel origin_mod_;  // origin_ mod dims_, in [0, dims_)
  // Occupancy as a bitset in storage order: queryBox skips 64 free voxels per word.
  HugePageVector<std::uint64_t> occupied_bits_;
  HugePageVector<std::uint64_t> inflated_bits_;  // storage order, like occupied_bits_
  HugePageVector<std::array<std::uint8_t, 3>> point_offset_;
  std::vector<Voxel> inflation_offsets_;
  struct InflationRow {
    int dy, dz, half_width;  // the sphere's voxels (dx, dy, dz) with |dx| <= half_width
  };
  std::vector<InflationRow> inflation_rows_;
  int reach_[3] = {0, 0, 0};  // largest |offset| of the sphere per axis
  std::size_t occupied_count_ = 0;
  static constexpr int kBlockShift = 3;  // change-tracking blocks of 8 voxels per axis
  Eigen::Vector3i block_dims_;           // blocks per axis, over storage residues
  HugePageVector<std::uint32_t> block_stamp_;
  std::uint32_t change_stamp_ = 0;
  // Stored points overwritten during the current insert() call, with their value before it: a
  // voxel hit by several points of one call (typical for a map cloud) ends where it started
  // when the same cloud is inserted again, and only a net move counts as a change. Bounded;
  // beyond the capacity a move is counted at once (conservative).
  struct Overwritten {
    std::size_t slot;
    std::array<std::uint8_t, 3> before;
  };
  std::vector<Overwritten> overwritten_;
  HugePageVector<std::uint64_t> overwritten_bits_;  // slots already in overwritten_
  void stampBlockOfSlot(std::size_t s);
  // Metre bounds of the window grown by a voxel: a point outside them is outside the window.
  void coarseBounds(double lo[3], double hi[3]) const;
  std::vector<Eigen::Vector3d> staged_;  // capacity = staging_capacity, reserved
  std::size_t staged_next_ = 0;          // first point of staged_ not inserted yet
  InsertStats totals_;
};

}  // namespace loong::mapping
