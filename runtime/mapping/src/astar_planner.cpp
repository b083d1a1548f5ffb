#include "loong/mapping/astar_planner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "loong/mapping/voxel_traversal.hpp"

namespace loong::mapping {

namespace {

constexpr std::int32_t kClosed = -1;
constexpr std::int32_t kNone = -1;

}  // namespace

const char* toString(SearchStatus status) {
  switch (status) {
    case SearchStatus::kFound:
      return "found";
    case SearchStatus::kStartOccupied:
      return "start-occupied";
    case SearchStatus::kGoalOccupied:
      return "goal-occupied";
    case SearchStatus::kNoPath:
      return "no-path";
    case SearchStatus::kBudgetExhausted:
      return "budget-exhausted";
    case SearchStatus::kStartBlocked:
      return "start-blocked";
    case SearchStatus::kGoalBlocked:
      return "goal-blocked";
    case SearchStatus::kStartOutsideWindow:
      return "start-outside-window";
    case SearchStatus::kInvalidInput:
      return "invalid-input";
  }
  return "unknown";
}

AStarPlanner::AStarPlanner(const SlidingVoxelMap& map, const AStarConfig& config)
    : map_(map), config_(config) {
  if (config.node_budget < 1 || config.node_budget > (std::size_t{1} << 24)) {
    throw std::invalid_argument("AStarConfig.node_budget must be in [1, 2^24], got " +
                                std::to_string(config.node_budget));
  }
  if (!std::isfinite(config.search_margin) || config.search_margin < 0.0) {
    throw std::invalid_argument("AStarConfig.search_margin must be finite and >= 0");
  }
  if (!std::isfinite(config.heuristic_weight) || config.heuristic_weight < 1.0 ||
      config.heuristic_weight > 100.0) {
    throw std::invalid_argument("AStarConfig.heuristic_weight must be in [1, 100], got " +
                                std::to_string(config.heuristic_weight));
  }
  if (std::isnan(config.z_min) || std::isnan(config.z_max) || !(config.z_min < config.z_max)) {
    throw std::invalid_argument("AStarConfig: z_min < z_max required (infinite: no bound)");
  }
  if (config.clearance_voxels < 0 || config.clearance_voxels > 50 ||
      !std::isfinite(config.clearance_penalty) || config.clearance_penalty < 0.0 ||
      config.clearance_penalty > 100.0) {
    throw std::invalid_argument(
        "AStarConfig: clearance_voxels in [0, 50] and clearance_penalty in [0, 100] required");
  }
  const double rr = config.relocation_radius / map.resolution();
  if (!std::isfinite(rr) || rr < 0.0 || rr > 20.0) {
    throw std::invalid_argument(
        "AStarConfig.relocation_radius must be finite, >= 0 and at most 20 voxels, got " +
        std::to_string(config.relocation_radius));
  }
  nodes_.reset(new Node[config.node_budget]);
  heap_.reserve(config.node_budget);
  path_.reserve(config.node_budget);
  // Open addressing at load factor <= 1/2 keeps probe sequences short. The hash picks one of
  // cap/64 buckets (see findSlot): table_shift_ = 64 - log2(cap / 64).
  std::size_t cap = 128;
  while (cap < 2 * config.node_budget) cap *= 2;
  table_shift_ = 64;
  for (std::size_t b = cap / 64; b > 1; b /= 2) --table_shift_;
  table_.assign(cap, Slot{0, kNone, 0, 0, 0.0});
  table_mask_ = cap - 1;

  int k = 0;
  for (int dz = -1; dz <= 1; ++dz) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        neighbour_[k] = Voxel(dx, dy, dz);
        neighbour_bit_[k] = (dx + 1) + 3 * (dy + 1) + 9 * (dz + 1);
        step_cost_[k] =
            std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz)) * map.resolution();
        ++k;
      }
    }
  }
  const int r = static_cast<int>(std::floor(rr + 1e-9));
  for (int dz = -r; dz <= r; ++dz) {
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        if (dx * dx + dy * dy + dz * dz <= rr * rr * (1.0 + 1e-9) + 1e-12) {
          relocation_offsets_.emplace_back(dx, dy, dz);
        }
      }
    }
  }
  std::stable_sort(
      relocation_offsets_.begin(), relocation_offsets_.end(),
      [](const Voxel& a, const Voxel& b) { return a.squaredNorm() < b.squaredNorm(); });
}

bool AStarPlanner::relocate(const Voxel& from, Voxel& to) const {
  for (const Voxel& d : relocation_offsets_) {
    const Voxel u = from + d;
    if (map_.inWindow(u) && !map_.inflated(u)) {
      to = u;
      return true;
    }
  }
  return false;
}

bool AStarPlanner::projectGoal(const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                               Voxel& to) const {
  // Walk the segment from the start until it leaves the window; the last free voxel seen is the
  // free voxel on the segment closest to the goal.
  bool found = false;
  traverseVoxels(start, goal, map_.resolution(), [&](const Voxel& v) {
    if (!map_.inWindow(v)) return false;
    if (!map_.inflated(v)) {
      to = v;
      found = true;
    }
    return true;
  });
  return found;
}

void AStarPlanner::setFrame() {
  // The window does not move during a search: its origin and the key/block strides are fixed.
  frame_origin_ = map_.windowOrigin();
  const Eigen::Vector3i& n = map_.dims();
  key_stride_y_ = n.x();
  key_stride_z_ = n.x() * n.y();
  block_stride_y_ = (n.x() + 3) >> 2;
  block_stride_z_ = block_stride_y_ * ((n.y() + 3) >> 2);
  for (int k = 0; k < 26; ++k) {
    neighbour_key_[k] =
        neighbour_[k].x() + key_stride_y_ * neighbour_[k].y() + key_stride_z_ * neighbour_[k].z();
  }
}

AStarPlanner::Slot* AStarPlanner::findSlot(const Voxel& v) {
  const Voxel l = v - frame_origin_;
  return findSlotLocal(l, l.x() + key_stride_y_ * l.y() + key_stride_z_ * l.z());
}

AStarPlanner::Slot* AStarPlanner::findSlotLocal(const Voxel& l, std::int32_t key) {
  // Locality-preserving hash: the 4x4x4 block of the voxel picks a run of 64 slots and the
  // position inside the block picks the slot in that run, so the 26 neighbours probed by one
  // expansion fall in a few cache lines instead of 26 random ones. l: window-local voxel, key:
  // its linear index (a neighbour's is the expanded node's plus neighbour_key_).
  const std::uint32_t block = static_cast<std::uint32_t>(
      (l.x() >> 2) + block_stride_y_ * (l.y() >> 2) + block_stride_z_ * (l.z() >> 2));
  const std::uint64_t inner =
      static_cast<std::uint64_t>((l.x() & 3) | ((l.y() & 3) << 2) | ((l.z() & 3) << 4));
  const std::uint64_t h =
      ((static_cast<std::uint64_t>(block) * 0x9E3779B97F4A7C15ULL) >> table_shift_) << 6;
  for (std::uint64_t i = (h | inner) & table_mask_;; i = (i + 1) & table_mask_) {
    Slot& s = table_[i];
    if (s.stamp != stamp_) {  // free slot: claim it for this key
      s.stamp = stamp_;
      s.key = key;
      s.node = kNone;
      s.closed = 0;
      return &s;
    }
    if (s.key == key) return &s;
  }
}

// A 4-ary heap: an expansion pushes or decreases up to 26 neighbours but pops once, so the
// sift-up (log4 instead of log2 levels) dominates; the wider sift-down of the single pop costs
// less than it saves (measured with callgrind on the front-end bench).
constexpr std::size_t kHeapArity = 4;

bool AStarPlanner::heapLess(std::int32_t a, std::int32_t b) const {
  const Node& na = nodes_[a];
  const Node& nb = nodes_[b];
  if (na.f != nb.f) return na.f < nb.f;
  return na.g > nb.g;  // equal f: prefer the deeper node, it is closer to the goal
}

void AStarPlanner::siftUp(std::size_t i) {
  const std::int32_t n = heap_[i];
  while (i > 0) {
    const std::size_t p = (i - 1) / kHeapArity;
    if (!heapLess(n, heap_[p])) break;
    heap_[i] = heap_[p];
    nodes_[heap_[i]].heap_index = static_cast<std::int32_t>(i);
    i = p;
  }
  heap_[i] = n;
  nodes_[n].heap_index = static_cast<std::int32_t>(i);
}

void AStarPlanner::siftDown(std::size_t i) {
  const std::int32_t n = heap_[i];
  const std::size_t size = heap_.size();
  while (true) {
    const std::size_t first = kHeapArity * i + 1;
    if (first >= size) break;
    const std::size_t last = std::min(first + kHeapArity, size);
    std::size_t c = first;
    for (std::size_t k = first + 1; k < last; ++k)
      if (heapLess(heap_[k], heap_[c])) c = k;
    if (!heapLess(heap_[c], n)) break;
    heap_[i] = heap_[c];
    nodes_[heap_[i]].heap_index = static_cast<std::int32_t>(i);
    i = c;
  }
  heap_[i] = n;
  nodes_[n].heap_index = static_cast<std::int32_t>(i);
}

void AStarPlanner::heapPush(std::int32_t n) {
  heap_.push_back(n);  // capacity == node_budget >= number of nodes: never reallocates
  siftUp(heap_.size() - 1);
}

std::int32_t AStarPlanner::heapPop() {
  const std::int32_t top = heap_.front();
  heap_.front() = heap_.back();
  heap_.pop_back();
  if (!heap_.empty()) siftDown(0);
  nodes_[top].heap_index = kClosed;
  return top;
}

void AStarPlanner::buildPath(std::int32_t last, AStarResult& result) {
  path_.clear();
  for (std::int32_t n = last; n != kNone; n = nodes_[n].parent) {
    path_.push_back(map_.voxelCentre(nodes_[n].v));
  }
  std::reverse(path_.begin(), path_.end());
  double len = 0.0;
  for (std::size_t i = 1; i < path_.size(); ++i) len += (path_[i] - path_[i - 1]).norm();
  result.path = std::span<const Eigen::Vector3d>(path_.data(), path_.size());
  result.length = len;
}

double AStarPlanner::stepScale(const Voxel& v) const {
  const int d = config_.clearance_voxels;
  if (d == 0 || config_.clearance_penalty == 0.0) return 1.0;
  for (int axis = 0; axis < 3; ++axis) {
    Voxel a = v, b = v;
    a[axis] += d;
    b[axis] -= d;
    if (map_.inflated(a) || map_.inflated(b)) return 1.0 + config_.clearance_penalty;
  }
  return 1.0;
}

AStarResult AStarPlanner::search(const Eigen::Vector3d& start, const Eigen::Vector3d& goal) {
  AStarResult result;
  path_.clear();
  if (!start.allFinite() || !goal.allFinite()) {
    result.status = SearchStatus::kInvalidInput;
    return result;
  }
  Voxel s;
  if (!map_.voxelOf(start, s)) {
    result.status = SearchStatus::kStartOutsideWindow;
    return result;
  }
  if (map_.inflated(s)) {
    if (!relocate(s, s)) {
      result.status = SearchStatus::kStartBlocked;
      return result;
    }
    result.start_relocated = true;
  }
  Voxel g;
  if (!map_.voxelOf(goal, g)) {
    // The start voxel is free and on the segment, so projection always finds a voxel.
    if (!projectGoal(map_.voxelCentre(s), goal, g)) g = s;
    result.goal_projected = true;
  } else if (map_.inflated(g)) {
    if (!relocate(g, g)) {
      result.status = SearchStatus::kGoalBlocked;
      return result;
    }
    result.goal_relocated = true;
  }
  result.start_voxel = s;
  result.goal_voxel = g;

  // Search region: bounding box of start and goal plus the margin, clipped to the window.
  const int margin = static_cast<int>(std::ceil(config_.search_margin / map_.resolution()));
  const Voxel lo = s.cwiseMin(g).array() - margin;
  const Voxel hi = s.cwiseMax(g).array() + margin;
  Voxel region_lo = lo.cwiseMax(map_.windowOrigin());
  Voxel region_hi = hi.cwiseMin(map_.windowMax());
  // The band: voxels whose centre lies in [z_min, z_max], widened to the start and goal voxels.
  const double res_z = map_.resolution();
  if (std::isfinite(config_.z_min))
    region_lo.z() = std::max(
        region_lo.z(),
        std::min({static_cast<int>(std::ceil(config_.z_min / res_z - 0.5)), s.z(), g.z()}));
  if (std::isfinite(config_.z_max))
    region_hi.z() = std::min(
        region_hi.z(),
        std::max({static_cast<int>(std::floor(config_.z_max / res_z - 0.5)), s.z(), g.z()}));

  setFrame();
  if (++stamp_ == 0) {  // stamp wrapped: invalidate every slot once
    for (Slot& slot : table_) slot.stamp = 0;
    stamp_ = 1;
  }
  heap_.clear();
  const double res = map_.resolution();
  const double h_scale = res * config_.heuristic_weight;
  // Euclidean, not the (tighter) octile distance: with heuristic_weight > 1 the octile term
  // drives the search diagonal-first, and the staircase grid paths it returns shorten to ~60 %
  // more segments on the SUPER map (more corridors per cycle) than the Euclidean ones.
  auto heuristic = [&](const Voxel& v) { return (v - g).cast<double>().norm() * h_scale; };

  std::int32_t used = 0;
  Slot* start_slot = findSlot(s);
  start_slot->node = 0;
  start_slot->g = 0.0;
  nodes_[0] =
      Node{s, 0.0, heuristic(s), kNone, 0, static_cast<std::uint32_t>(start_slot - table_.data())};
  used = 1;
  heapPush(0);
  std::int32_t best = 0;
  double best_h = nodes_[0].f;
  bool exhausted = false;
  const auto budget = static_cast<std::int32_t>(config_.node_budget);

  while (!heap_.empty() && !exhausted) {
    const std::int32_t cur = heapPop();
    ++result.expansions;
    const Node node = nodes_[cur];
    table_[node.slot].closed = 1;
    const double h = node.f - node.g;
    if (h < best_h) {
      best_h = h;
      best = cur;
    }
    if (node.v == g) {
      buildPath(cur, result);
      result.cost = node.g;
      result.nodes_created = static_cast<std::size_t>(used);
      result.status = result.start_relocated  ? SearchStatus::kStartOccupied
                      : result.goal_relocated ? SearchStatus::kGoalOccupied
                                              : SearchStatus::kFound;
      return result;
    }
    // Inflated or outside the region, for all 26 neighbours at once.
    const std::uint32_t blocked = map_.blockedNeighbours(node.v, region_lo, region_hi);
    const Voxel node_local = node.v - frame_origin_;
    const std::int32_t node_key =
        node_local.x() + key_stride_y_ * node_local.y() + key_stride_z_ * node_local.z();
    for (int k = 0; k < 26; ++k) {
      if ((blocked >> neighbour_bit_[k]) & 1u) continue;
      Slot* slot = findSlotLocal(node_local + neighbour_[k], node_key + neighbour_key_[k]);
      const Voxel u = node.v + neighbour_[k];
      // The factor of u is computed once, when u is first seen (6 bit lookups), not per edge.
      if (slot->node == kNone) slot->step_scale = stepScale(u);
      const double ng = node.g + step_cost_[k] * slot->step_scale;
      if (slot->node == kNone) {
        if (used == budget) {
          exhausted = true;
          break;
        }
        const std::int32_t n = used++;
        nodes_[n] = Node{u,   ng, ng + heuristic(u),
                         cur, 0,  static_cast<std::uint32_t>(slot - table_.data())};
        slot->node = n;
        slot->g = ng;
        heapPush(n);
      } else {
        if (slot->closed != 0 || ng >= slot->g) continue;
        slot->g = ng;
        Node& other = nodes_[slot->node];
        other.f += ng - other.g;
        other.g = ng;
        other.parent = cur;
        siftUp(static_cast<std::size_t>(other.heap_index));
      }
    }
  }
  result.nodes_created = static_cast<std::size_t>(used);
  if (exhausted) {
    buildPath(best, result);
    result.status = SearchStatus::kBudgetExhausted;
  } else {
    result.status = SearchStatus::kNoPath;
  }
  return result;
}

}  // namespace loong::mapping
