#include "loong/mapping/sliding_voxel_map.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace loong::mapping {

namespace {

// Keeps voxel arithmetic far from int32 overflow even for the largest allowed window.
constexpr double kMaxAbsVoxel = 1.0e8;

bool allFinite(const Eigen::Vector3d& p) {
  return p.allFinite();
}

}  // namespace

SlidingVoxelMap::SlidingVoxelMap(const LocalMapConfig& config, const Eigen::Vector3d& centre) {
  validate(config);
  resolution_ = config.resolution;
  keep_first_point_ = config.keep_first_point;
  for (int a = 0; a < 3; ++a) {
    dims_[a] = static_cast<int>(std::round(config.window_size[a] / resolution_));
  }
  sx_ = static_cast<std::size_t>(dims_.x());
  sy_ = static_cast<std::size_t>(dims_.y());
  const std::size_t cells = sx_ * sy_ * static_cast<std::size_t>(dims_.z());
  occupied_bits_.assign((cells + 63) / 64, 0);
  inflated_bits_.assign((cells + 63) / 64, 0);
  for (int a = 0; a < 3; ++a) block_dims_[a] = (dims_[a] + (1 << kBlockShift) - 1) >> kBlockShift;
  block_stamp_.assign(static_cast<std::size_t>(block_dims_.prod()), 0);
  overwritten_bits_.assign((cells + 63) / 64, 0);
  overwritten_.reserve(std::min<std::size_t>(cells, std::size_t{1} << 18));
  point_offset_.assign(cells, {0, 0, 0});
  staged_.reserve(config.staging_capacity);

  // Sphere of voxel offsets whose centres are within the inflation radius. The relative
  // tolerance makes a radius of exactly k voxels include the voxels at distance k.
  const double rv = config.inflation_radius / resolution_;
  const int r = static_cast<int>(std::floor(rv + 1e-9));
  const double r2 = rv * rv * (1.0 + 1e-9) + 1e-12;
  for (int dz = -r; dz <= r; ++dz) {
    for (int dy = -r; dy <= r; ++dy) {
      int half_width = -1;  // a ball's row is the contiguous run |dx| <= half_width
      for (int dx = -r; dx <= r; ++dx) {
        if (dx * dx + dy * dy + dz * dz <= r2) {
          inflation_offsets_.emplace_back(dx, dy, dz);
          half_width = std::max(half_width, std::abs(dx));
        }
      }
      if (half_width >= 0) inflation_rows_.push_back({dy, dz, half_width});
    }
  }
  for (const Voxel& d : inflation_offsets_)
    for (int a = 0; a < 3; ++a) reach_[a] = std::max(reach_[a], std::abs(d[a]));
  setOrigin(originFor(centre));
}

void SlidingVoxelMap::setOrigin(const Voxel& origin) {
  origin_ = origin;
  for (int a = 0; a < 3; ++a) {
    const int m = origin[a] % dims_[a];
    origin_mod_[a] = m < 0 ? m + dims_[a] : m;
  }
}

Voxel SlidingVoxelMap::originFor(const Eigen::Vector3d& centre) const {
  if (!allFinite(centre)) {
    throw std::invalid_argument("SlidingVoxelMap: window centre must be finite");
  }
  Voxel o;
  for (int a = 0; a < 3; ++a) {
    const double c = std::floor(centre[a] / resolution_);
    if (std::abs(c) > kMaxAbsVoxel) {
      throw std::invalid_argument("SlidingVoxelMap: window centre coordinate " +
                                  std::to_string(centre[a]) + " is too far from the origin");
    }
    o[a] = static_cast<int>(c) - dims_[a] / 2;
  }
  return o;
}

void SlidingVoxelMap::recenter(const Eigen::Vector3d& centre) {
  const Voxel target = originFor(centre);
  for (int a = 0; a < 3; ++a) {
    if (target[a] != origin_[a]) shiftAxis(a, target[a] - origin_[a]);
  }
}

namespace {

// Calls f(first storage index, length, global x of the first voxel, y, z) for every x-row of the
// global voxel box [lo, hi] (inclusive, already clipped to the window). A row is contiguous in
// storage except for one wrap of the ring buffer, so it comes as at most two ranges.
template <class ResidueFn, class F>
void forEachRowRange(const Voxel& lo, const Voxel& hi, const Eigen::Vector3i& dims, std::size_t sx,
                     std::size_t sy, ResidueFn&& residue, F&& f) {
  const int nx = hi.x() - lo.x() + 1;
  const int mx0 = residue(0, lo.x());
  const int first = std::min(nx, dims.x() - mx0);
  for (int z = lo.z(); z <= hi.z(); ++z) {
    const std::size_t sz = static_cast<std::size_t>(residue(2, z));
    for (int y = lo.y(); y <= hi.y(); ++y) {
      const std::size_t row = sx * (static_cast<std::size_t>(residue(1, y)) + sy * sz);
      f(row + static_cast<std::size_t>(mx0), first, lo.x(), y, z);
      if (first < nx) f(row, nx - first, lo.x() + first, y, z);
    }
  }
}

// Sets / clears bits [begin, begin + len) of a bitset.
void setBits(HugePageVector<std::uint64_t>& bits, std::size_t begin, std::size_t len) {
  for (std::size_t pos = begin, end = begin + len; pos < end;) {
    const unsigned off = static_cast<unsigned>(pos & 63);
    const std::size_t n = std::min<std::size_t>(64 - off, end - pos);
    const std::uint64_t mask = n == 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << n) - 1) << off;
    bits[pos >> 6] |= mask;
    pos += n;
  }
}
std::size_t countBits(const HugePageVector<std::uint64_t>& bits, std::size_t begin,
                      std::size_t len) {
  std::size_t count = 0;
  for (std::size_t pos = begin, end = begin + len; pos < end;) {
    const unsigned off = static_cast<unsigned>(pos & 63);
    const std::size_t n = std::min<std::size_t>(64 - off, end - pos);
    const std::uint64_t mask = n == 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << n) - 1) << off;
    count += static_cast<std::size_t>(std::popcount(bits[pos >> 6] & mask));
    pos += n;
  }
  return count;
}
void clearBits(HugePageVector<std::uint64_t>& bits, std::size_t begin, std::size_t len) {
  for (std::size_t pos = begin, end = begin + len; pos < end;) {
    const unsigned off = static_cast<unsigned>(pos & 63);
    const std::size_t n = std::min<std::size_t>(64 - off, end - pos);
    const std::uint64_t mask = n == 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << n) - 1) << off;
    bits[pos >> 6] &= ~mask;
    pos += n;
  }
}

// Clips the inclusive voxel box [lo, hi] to the window [origin, origin + dims); false if empty.
bool clipToWindow(Voxel& lo, Voxel& hi, const Voxel& origin, const Eigen::Vector3i& dims) {
  lo = lo.cwiseMax(origin);
  hi = hi.cwiseMin(origin + dims - Voxel::Ones());
  return (lo.array() <= hi.array()).all();
}

}  // namespace

template <class F>
void SlidingVoxelMap::forEachOccupiedInBox(Voxel lo, Voxel hi, F&& f) const {
  if (!clipToWindow(lo, hi, origin_, dims_)) return;
  const auto residue_of = [this](int axis, int g) { return residue(axis, g); };
  forEachRowRange(
      lo, hi, dims_, sx_, sy_, residue_of, [&](std::size_t base, int len, int x0, int y, int z) {
        const std::size_t end = base + static_cast<std::size_t>(len);
        for (std::size_t pos = base; pos < end;) {
          const unsigned off = static_cast<unsigned>(pos & 63);
          const std::size_t avail = std::min<std::size_t>(64 - off, end - pos);
          // A copy of the word: f may clear bits of voxels already visited.
          std::uint64_t bits = occupied_bits_[pos >> 6] >> off;
          if (avail < 64) bits &= (std::uint64_t{1} << avail) - 1;
          while (bits != 0) {
            const std::size_t s = pos + static_cast<std::size_t>(std::countr_zero(bits));
            bits &= bits - 1;
            f(Voxel(x0 + static_cast<int>(s - base), y, z), s);
          }
          pos += avail;
        }
      });
}

void SlidingVoxelMap::dilate(const Voxel& v, const Voxel& lo, const Voxel& hi) {
  for (const InflationRow& r : inflation_rows_) {
    const int y = v.y() + r.dy, z = v.z() + r.dz;
    if (y < lo.y() || y >= hi.y() || z < lo.z() || z >= hi.z()) continue;
    const int x0 = std::max(v.x() - r.half_width, lo.x());
    const int x1 = std::min(v.x() + r.half_width + 1, hi.x());
    if (x0 >= x1) continue;
    const std::size_t row = sx_ * (static_cast<std::size_t>(residue(1, y)) +
                                   sy_ * static_cast<std::size_t>(residue(2, z)));
    const int m0 = residue(0, x0);
    const int len = x1 - x0;
    const int first = std::min(len, dims_.x() - m0);
    setBits(inflated_bits_, row + static_cast<std::size_t>(m0), static_cast<std::size_t>(first));
    if (first < len) setBits(inflated_bits_, row, static_cast<std::size_t>(len - first));
  }
}

void SlidingVoxelMap::recomputeInflation(int axis, int lo, int hi) {
  Voxel box_lo = origin_, box_end = origin_ + dims_;
  box_lo[axis] = std::max(lo, origin_[axis]);
  box_end[axis] = std::min(hi, origin_[axis] + dims_[axis]);
  if (box_lo[axis] >= box_end[axis]) return;
  const auto residue_of = [this](int a, int g) { return residue(a, g); };
  forEachRowRange(box_lo, box_end - Voxel::Ones(), dims_, sx_, sy_, residue_of,
                  [&](std::size_t base, int len, int, int, int) {
                    clearBits(inflated_bits_, base, static_cast<std::size_t>(len));
                  });
  Voxel src_lo = box_lo, src_hi = box_end - Voxel::Ones();
  src_lo[axis] -= reach_[axis];
  src_hi[axis] += reach_[axis];
  forEachOccupiedInBox(src_lo, src_hi,
                       [&](const Voxel& v, std::size_t) { dilate(v, box_lo, box_end); });
}

void SlidingVoxelMap::shiftAxis(int axis, int shift) {
  const int n = dims_[axis];
  if (std::abs(shift) >= n) {  // nothing survives
    clear();
    Voxel o = origin_;
    o[axis] += shift;
    setOrigin(o);
    return;
  }
  const int o = origin_[axis];
  const int leave_lo = shift > 0 ? o : o + n + shift;
  const int leave_hi = shift > 0 ? o + shift : o + n;
  const int enter_lo = shift > 0 ? o + n : o + shift;
  const int enter_hi = shift > 0 ? o + n + shift : o;

  // 1. Forget the voxels that leave; their storage is reused for the entering ones, which start
  //    empty.
  Voxel slab_lo = origin_, slab_hi = origin_ + dims_ - Voxel::Ones();
  slab_lo[axis] = leave_lo;
  slab_hi[axis] = leave_hi - 1;
  const auto residue_of = [this](int a, int g) { return residue(a, g); };
  forEachRowRange(
      slab_lo, slab_hi, dims_, sx_, sy_, residue_of, [&](std::size_t base, int len, int, int, int) {
        occupied_count_ -= countBits(occupied_bits_, base, static_cast<std::size_t>(len));
        clearBits(occupied_bits_, base, static_cast<std::size_t>(len));
        clearBits(inflated_bits_, base, static_cast<std::size_t>(len));
      });
  Voxel moved = origin_;
  moved[axis] += shift;
  setOrigin(moved);

  // 2. Only voxels within reach of the side that left can have lost inflation, and the entering
  //    slab only gets it from survivors within reach: recompute both bands.
  const int r = reach_[axis];
  if (shift > 0) {
    recomputeInflation(axis, leave_hi, leave_hi + r);
  } else {
    recomputeInflation(axis, leave_lo - r, leave_lo);
  }
  recomputeInflation(axis, enter_lo, enter_hi);
}

void SlidingVoxelMap::clear() {
  std::fill(occupied_bits_.begin(), occupied_bits_.end(), 0);
  std::fill(inflated_bits_.begin(), inflated_bits_.end(), 0);
  occupied_count_ = 0;
  staged_.clear();
  staged_next_ = 0;
}

bool SlidingVoxelMap::voxelOf(const Eigen::Vector3d& p, Voxel& v) const {
  if (!allFinite(p)) return false;
  for (int a = 0; a < 3; ++a) {
    // Compare in double before converting so that huge coordinates cannot overflow an int.
    const double q = std::floor(p[a] / resolution_);
    if (q < origin_[a] || q >= static_cast<double>(origin_[a]) + dims_[a]) return false;
    v[a] = static_cast<int>(q);
  }
  return true;
}

void SlidingVoxelMap::markOccupied(const Voxel& v, std::size_t s, const Eigen::Vector3d& p) {
  if (keep_first_point_ && occupiedBit(s)) return;  // its point stays: nothing changes
  std::array<std::uint8_t, 3> q;
  for (int a = 0; a < 3; ++a) {
    // 256 bins per voxel edge, reconstructed at the bin centre: error <= res/512 per axis and
    // the reconstructed point always lies strictly inside its voxel.
    const double f = std::floor((p[a] / resolution_ - v[a]) * 256.0);
    q[a] = static_cast<std::uint8_t>(std::clamp(f, 0.0, 255.0));
  }
  if (!occupiedBit(s)) {
    setBit(s);
    ++occupied_count_;
    dilate(v, origin_, origin_ + dims_);
    stampBlockOfSlot(s);
  } else if (point_offset_[s] != q && ((overwritten_bits_[s >> 6] >> (s & 63)) & 1) == 0) {
    if (overwritten_.size() < overwritten_.capacity()) {
      overwritten_bits_[s >> 6] |= std::uint64_t{1} << (s & 63);
      overwritten_.push_back({s, point_offset_[s]});
    } else {
      stampBlockOfSlot(s);
    }
  }
  point_offset_[s] = q;
}

InsertStats SlidingVoxelMap::insert(std::span<const Eigen::Vector3d> points) {
  InsertStats st;
  ++change_stamp_;  // compared by difference: wraps harmlessly for stamps < 2^31 calls apart
  // Each point touches two random cache lines of a tens-of-MB window (occupancy word, stored
  // point). Locate a batch first and prefetch its lines, then update in input order (so the
  // latest point of a voxel still wins): the memory latencies overlap instead of adding up.
  constexpr std::size_t kBatch = 32;
  Voxel voxels[kBatch];
  std::size_t slots[kBatch];
  const Eigen::Vector3d* batch_points[kBatch];
  // Most points of a frame lie outside the window (a window one flight band high sees the
  // ground returns of a 360-degree LiDAR below it): reject them by comparing in metres against
  // the window grown by a voxel, before voxelOf's divisions. A point rejected here is outside
  // whatever floor(p / res) rounds to; the ones near the window go through voxelOf as before.
  double lo_m[3], hi_m[3];
  coarseBounds(lo_m, hi_m);
  const auto far_outside = [&](const Eigen::Vector3d& p) {
    return p.z() < lo_m[2] || p.z() >= hi_m[2] || p.x() < lo_m[0] || p.x() >= hi_m[0] ||
           p.y() < lo_m[1] || p.y() >= hi_m[1];
  };
  for (std::size_t begin = 0; begin < points.size(); begin += kBatch) {
    const std::size_t end = std::min(points.size(), begin + kBatch);
    std::size_t n = 0;
    for (std::size_t i = begin; i < end; ++i) {
      const Eigen::Vector3d& p = points[i];
      if (!allFinite(p)) {
        ++st.non_finite;
        continue;
      }
      if (far_outside(p) || !voxelOf(p, voxels[n])) {
        ++st.outside_window;
        continue;
      }
      slots[n] = storageIndex(voxels[n]);
      __builtin_prefetch(&occupied_bits_[slots[n] >> 6], 1);
      // Keeping first points, only a new voxel writes its point (rare once the map has been
      // seen): the occupancy line alone is prefetched.
      if (!keep_first_point_) __builtin_prefetch(&point_offset_[slots[n]], 1);
      batch_points[n] = &p;
      ++n;
    }
    for (std::size_t k = 0; k < n; ++k) {
      if (!occupiedBit(slots[k])) ++st.new_voxels;
      markOccupied(voxels[k], slots[k], *batch_points[k]);
      ++st.inserted;
    }
  }
  // Net moves of stored points (see overwritten_).
  for (const Overwritten& o : overwritten_) {
    overwritten_bits_[o.slot >> 6] &= ~(std::uint64_t{1} << (o.slot & 63));
    if (point_offset_[o.slot] != o.before) stampBlockOfSlot(o.slot);
  }
  overwritten_.clear();
  totals_.inserted += st.inserted;
  totals_.new_voxels += st.new_voxels;
  totals_.outside_window += st.outside_window;
  totals_.non_finite += st.non_finite;
  return st;
}

void SlidingVoxelMap::coarseBounds(double lo[3], double hi[3]) const {
  for (int a = 0; a < 3; ++a) {
    lo[a] = (origin_[a] - 1.0) * resolution_;
    hi[a] = (static_cast<double>(origin_[a]) + dims_[a] + 1.0) * resolution_;
  }
}

InsertStats SlidingVoxelMap::stage(std::span<const Eigen::Vector3d> points) {
  InsertStats st = insertStaged(stagedCount());  // the previous frame's rest first
  staged_.clear();
  staged_next_ = 0;
  double lo[3], hi[3];
  coarseBounds(lo, hi);
  std::size_t i = 0;
  for (; i < points.size() && staged_.size() < staged_.capacity(); ++i) {
    const Eigen::Vector3d& p = points[i];
    // The negated comparisons also reject NaN; insert() counts what remains outside.
    if (!(p.z() >= lo[2] && p.z() < hi[2] && p.x() >= lo[0] && p.x() < hi[0] && p.y() >= lo[1] &&
          p.y() < hi[1])) {
      if (allFinite(p)) {
        ++st.outside_window;
      } else {
        ++st.non_finite;
      }
      continue;
    }
    staged_.push_back(p);
  }
  totals_.outside_window += st.outside_window;
  totals_.non_finite += st.non_finite;
  if (i < points.size()) {  // beyond the capacity: all at once, in the frame's order
    const InsertStats head = insertStaged(stagedCount());
    const InsertStats rest = insert(points.subspan(i));
    st.inserted += head.inserted;
    st.new_voxels += head.new_voxels;
    st.inserted += rest.inserted;
    st.new_voxels += rest.new_voxels;
    st.outside_window += rest.outside_window;
    st.non_finite += rest.non_finite;
  }
  return st;
}

InsertStats SlidingVoxelMap::insertStaged(std::size_t max_points) {
  const std::size_t n = std::min(max_points, stagedCount());
  if (n == 0) return {};
  const InsertStats st = insert(std::span<const Eigen::Vector3d>(staged_).subspan(staged_next_, n));
  staged_next_ += n;
  return st;
}

std::uint16_t SlidingVoxelMap::inflationCount(const Voxel& v) const {
  if (!inWindow(v)) return 0;
  std::uint16_t count = 0;
  for (const Voxel& d : inflation_offsets_) count += occupied(v - d) ? 1 : 0;  // symmetric ball
  return count;
}

bool SlidingVoxelMap::occupiedAt(const Eigen::Vector3d& p) const {
  Voxel v;
  return voxelOf(p, v) && occupiedBit(storageIndex(v));
}

bool SlidingVoxelMap::inflatedAt(const Eigen::Vector3d& p) const {
  Voxel v;
  return voxelOf(p, v) && inflatedBit(storageIndex(v));
}

Eigen::Vector3d SlidingVoxelMap::storedPoint(const Voxel& v) const {
  if (!occupied(v)) return voxelCentre(v);
  const auto& q = point_offset_[storageIndex(v)];
  Eigen::Vector3d p;
  for (int a = 0; a < 3; ++a) p[a] = (v[a] + (q[a] + 0.5) / 256.0) * resolution_;
  return p;
}

void SlidingVoxelMap::stampBlockOfSlot(std::size_t s) {
  const std::size_t rx = s % sx_, ry = (s / sx_) % sy_, rz = s / (sx_ * sy_);
  const std::size_t bx = rx >> kBlockShift, by = ry >> kBlockShift, bz = rz >> kBlockShift;
  block_stamp_[bx + static_cast<std::size_t>(block_dims_.x()) *
                        (by + static_cast<std::size_t>(block_dims_.y()) * bz)] = change_stamp_;
}

bool SlidingVoxelMap::blockChangedSince(int bx, int by, int bz, std::uint32_t stamp) const {
  const std::size_t b =
      static_cast<std::size_t>(bx + block_dims_.x() * (by + block_dims_.y() * bz));
  // Stamps are compared as differences so that a wrap of the counter is harmless.
  return static_cast<std::int32_t>(block_stamp_[b] - stamp) > 0;
}

bool SlidingVoxelMap::changedSince(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                   std::uint32_t stamp) const {
  if (!allFinite(lo) || !allFinite(hi)) {
    throw std::invalid_argument("SlidingVoxelMap::changedSince: box corners must be finite");
  }
  ResidueIntervals iv;
  if (!residueIntervals(lo, hi, iv)) return false;
  for (int iz = 0; iz < iv.count[2]; ++iz)
    for (int bz = iv.first[2][iz] >> kBlockShift; bz <= iv.last[2][iz] >> kBlockShift; ++bz)
      for (int iy = 0; iy < iv.count[1]; ++iy)
        for (int by = iv.first[1][iy] >> kBlockShift; by <= iv.last[1][iy] >> kBlockShift; ++by)
          for (int ix = 0; ix < iv.count[0]; ++ix)
            for (int bx = iv.first[0][ix] >> kBlockShift; bx <= iv.last[0][ix] >> kBlockShift; ++bx)
              if (blockChangedSince(bx, by, bz, stamp)) return true;
  return false;
}

std::uint32_t SlidingVoxelMap::blockedNeighbours(const Voxel& v, const Voxel& box_lo,
                                                 const Voxel& box_hi) const {
  // Per axis and offset d = -1, 0, 1: the storage residue, or -1 outside the box/window.
  int res[3][3];
  for (int a = 0; a < 3; ++a) {
    const int lo = std::max(box_lo[a], origin_[a]);
    const int hi = std::min(box_hi[a], origin_[a] + dims_[a] - 1);
    for (int d = 0; d < 3; ++d) {
      const int g = v[a] + d - 1;
      res[a][d] = g >= lo && g <= hi ? residue(a, g) : -1;
    }
  }
  std::uint32_t blocked = 0;
  for (int dz = 0; dz < 3; ++dz) {
    for (int dy = 0; dy < 3; ++dy) {
      const int bit = 3 * dy + 9 * dz;
      if (res[2][dz] < 0 || res[1][dy] < 0) {
        blocked |= 7u << bit;
        continue;
      }
      const std::size_t row =
          sx_ * (static_cast<std::size_t>(res[1][dy]) + sy_ * static_cast<std::size_t>(res[2][dz]));
      for (int dx = 0; dx < 3; ++dx) {
        const bool b = res[0][dx] < 0 || inflatedBit(row + static_cast<std::size_t>(res[0][dx]));
        blocked |= static_cast<std::uint32_t>(b) << (bit + dx);
      }
    }
  }
  return blocked;
}

bool SlidingVoxelMap::residueIntervals(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                       ResidueIntervals& out) const {
  for (int a = 0; a < 3; ++a) {
    const double l = std::max(std::floor(lo[a] / resolution_), static_cast<double>(origin_[a]));
    const double h =
        std::min(std::floor(hi[a] / resolution_), static_cast<double>(origin_[a]) + dims_[a] - 1.0);
    if (l > h) return false;
    const int g0 = static_cast<int>(l);
    const int r0 = residue(a, g0);
    const int r1 = residue(a, static_cast<int>(h));
    out.first[a][0] = r0;
    out.global[a][0] = g0;
    if (r0 <= r1) {
      out.count[a] = 1;
      out.last[a][0] = r1;
    } else {  // residues r0..dims-1 hold globals g0.., then 0..r1 continue after the wrap
      out.count[a] = 2;
      out.last[a][0] = dims_[a] - 1;
      out.first[a][1] = 0;
      out.last[a][1] = r1;
      out.global[a][1] = g0 + dims_[a] - r0;
    }
  }
  return true;
}

namespace {

// (q + 0.5) / 256 for every 8-bit point offset q: exact in double, so a table lookup gives the
// same point as the arithmetic, without three int-to-double conversions, adds and multiplies per
// point (the corridor crop returns ~10^4 points per fresh corridor on the SUPER map).
constexpr std::array<double, 256> kOffsetFraction = [] {
  std::array<double, 256> t{};
  for (int q = 0; q < 256; ++q) t[static_cast<std::size_t>(q)] = (q + 0.5) / 256.0;
  return t;
}();

}  // namespace

void SlidingVoxelMap::appendPointsInBox(const Voxel& vlo, const Voxel& vhi,
                                        const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                        std::vector<Eigen::Vector3d>& out) const {
  forEachOccupiedInBox(vlo, vhi, [&](const Voxel& v, std::size_t s) {
    const auto& q = point_offset_[s];
    const Eigen::Vector3d p((v.x() + kOffsetFraction[q[0]]) * resolution_,
                            (v.y() + kOffsetFraction[q[1]]) * resolution_,
                            (v.z() + kOffsetFraction[q[2]]) * resolution_);
    // Border voxels may hold points just outside the box: return only points inside it.
    if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all()) out.push_back(p);
  });
}

std::size_t SlidingVoxelMap::queryChangedSince(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                               std::uint32_t stamp,
                                               std::vector<Eigen::Vector3d>& out) const {
  if (!allFinite(lo) || !allFinite(hi)) {
    throw std::invalid_argument("SlidingVoxelMap::queryChangedSince: box corners must be finite");
  }
  out.clear();
  ResidueIntervals iv;
  if (!residueIntervals(lo, hi, iv)) return 0;
  constexpr int kB = 1 << kBlockShift;
  // Global voxel range of block `b` of interval `i` on `axis`, clipped to the interval.
  const auto range = [&](int axis, int i, int b, int& g_lo, int& g_hi) {
    const int r_lo = std::max(b * kB, iv.first[axis][i]);
    const int r_hi = std::min(b * kB + kB - 1, iv.last[axis][i]);
    g_lo = iv.global[axis][i] + (r_lo - iv.first[axis][i]);
    g_hi = iv.global[axis][i] + (r_hi - iv.first[axis][i]);
  };
  Voxel vlo, vhi;
  for (int iz = 0; iz < iv.count[2]; ++iz)
    for (int bz = iv.first[2][iz] >> kBlockShift; bz <= iv.last[2][iz] >> kBlockShift; ++bz) {
      range(2, iz, bz, vlo.z(), vhi.z());
      for (int iy = 0; iy < iv.count[1]; ++iy)
        for (int by = iv.first[1][iy] >> kBlockShift; by <= iv.last[1][iy] >> kBlockShift; ++by) {
          range(1, iy, by, vlo.y(), vhi.y());
          for (int ix = 0; ix < iv.count[0]; ++ix) {
            const int bx_end = iv.last[0][ix] >> kBlockShift;
            // Runs of consecutive changed blocks along x are scanned as one box: when every
            // block changed, this walks the same rows as queryBox.
            for (int bx = iv.first[0][ix] >> kBlockShift; bx <= bx_end;) {
              const auto changed = [&](int x) { return blockChangedSince(x, by, bz, stamp); };
              if (!changed(bx)) {
                ++bx;
                continue;
              }
              int run_end = bx;
              while (run_end + 1 <= bx_end && changed(run_end + 1)) ++run_end;
              int unused = 0;
              range(0, ix, bx, vlo.x(), unused);
              range(0, ix, run_end, unused, vhi.x());
              appendPointsInBox(vlo, vhi, lo, hi, out);
              bx = run_end + 1;
            }
          }
        }
    }
  return out.size();
}

std::size_t SlidingVoxelMap::queryBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                      std::vector<Eigen::Vector3d>& out) const {
  if (!allFinite(lo) || !allFinite(hi)) {
    throw std::invalid_argument("SlidingVoxelMap::queryBox: box corners must be finite");
  }
  out.clear();
  Voxel b, e;  // inclusive voxel range, clipped to the window in double to avoid overflow
  for (int a = 0; a < 3; ++a) {
    const double l = std::max(std::floor(lo[a] / resolution_), static_cast<double>(origin_[a]));
    const double h =
        std::min(std::floor(hi[a] / resolution_), static_cast<double>(origin_[a]) + dims_[a] - 1.0);
    if (l > h) return 0;
    b[a] = static_cast<int>(l);
    e[a] = static_cast<int>(h);
  }
  // Scans the occupancy bitset row by row, 64 voxels per word (the map is mostly free space;
  // this is the corridor crop of every front-end cycle).
  appendPointsInBox(b, e, lo, hi, out);
  return out.size();
}

}  // namespace loong::mapping
