#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "loong/mapping/sliding_voxel_map.hpp"

namespace loong::mapping {

enum class SearchStatus {
  kFound,            // path from the start voxel to the goal voxel
  kStartOccupied,    // start was inside an inflated obstacle: path starts at the nearest free voxel
  kGoalOccupied,     // goal was inside an inflated obstacle: path ends at the nearest free voxel
  kNoPath,           // the goal voxel is unreachable inside the search region (empty path)
  kBudgetExhausted,  // node budget used up: path leads to the expanded voxel closest to the goal
  kStartBlocked,     // start occupied and no free voxel within relocation_radius (empty path)
  kGoalBlocked,      // goal occupied and no free voxel within relocation_radius (empty path)
  kStartOutsideWindow,  // start is not inside the local window (empty path)
  kInvalidInput,        // NaN / Inf in start or goal (empty path)
};

const char* toString(SearchStatus status);

struct AStarConfig {
  // Maximum number of search nodes created per query; the node pool, open list, hash table and
  // path buffer are sized from it once, in the constructor.
  std::size_t node_budget = 200000;
  // The search is confined to the bounding box of start and goal grown by this margin [m] and
  // clipped to the window: bounds the work when the goal is unreachable.
  double search_margin = 3.0;
  // An occupied start/goal is moved to the nearest free voxel within this radius [m].
  double relocation_radius = 0.6;
  // f = g + w * h. w = 1 gives shortest grid paths; w > 1 (weighted A*) expands far fewer
  // nodes in 3-D clutter and still bounds the path length by w times the shortest (the bound
  // holds without re-expansions for a consistent h, Likhachev et al., ARA*, 2003).
  double heuristic_weight = 1.0;
  // Heights of the voxel centres the search may use [m] (a flight band narrower than the map
  // window: the window may hold obstacles below and above the band for the corridors to see;
  // the path must not use that room). The start's and goal's own heights are always allowed.
  // Clearance preference: entering a voxel that has an inflated voxel clearance_voxels away
  // along an axis (so lies within that distance of the inflated region) costs (1 +
  // clearance_penalty) times its step. Paths then take open space over a tight passage when it
  // costs less than clearance_penalty times the passage's length more; a path that must go
  // through the passage still does. 0 voxels: off (pure shortest paths).
  int clearance_voxels = 0;
  double clearance_penalty = 0.0;
  double z_min = -std::numeric_limits<double>::infinity();
  double z_max = std::numeric_limits<double>::infinity();
};

struct AStarResult {
  SearchStatus status = SearchStatus::kInvalidInput;
  // Voxel centres from start to goal (26-connected steps). Points into the planner's buffer:
  // valid until the next search().
  std::span<const Eigen::Vector3d> path;
  double length = 0.0;  // sum of the segment lengths of `path` [m]
  double cost = 0.0;    // sum of the step costs (length with the clearance penalty) [m]
  std::size_t expansions = 0;
  std::size_t nodes_created = 0;
  bool start_relocated = false;
  bool goal_relocated = false;
  bool goal_projected = false;  // goal was outside the window: replaced by a voxel on the segment
  Voxel start_voxel = Voxel::Zero();  // voxels actually searched between
  Voxel goal_voxel = Voxel::Zero();
};

// A* on the inflated occupancy of a SlidingVoxelMap: 26-connected moves with their Euclidean
// lengths as costs and the Euclidean distance as heuristic (admissible and consistent, so with
// heuristic_weight 1 the result is a shortest grid path; closed nodes are never re-opened). Moves
// between any two free voxels are allowed, including diagonals that pass an edge or corner shared
// with blocked voxels.
//
// All memory is allocated in the constructor; search() does not allocate.
class AStarPlanner {
 public:
  // Keeps a reference to `map` (it must outlive the planner). Throws std::invalid_argument on a
  // bad config.
  AStarPlanner(const SlidingVoxelMap& map, const AStarConfig& config);

  // Start: any point (e.g. p_G of the previous MPCC plan). Goal: any point; one outside the
  // window is projected to the free voxel closest to it on the segment start -> goal inside the
  // window. Never throws.
  AStarResult search(const Eigen::Vector3d& start, const Eigen::Vector3d& goal);

  const AStarConfig& config() const { return config_; }

 private:
  struct Node {
    Voxel v;
    double g;
    double f;
    std::int32_t parent;
    std::int32_t heap_index;  // position in heap_, or kClosed
    std::uint32_t slot;       // its hash-table slot
  };
  // The closed flag and g live in the slot as well, so that checking a neighbour (the hot loop)
  // reads only the block-local table, not the node pool in creation order.
  struct Slot {
    std::int32_t key;
    std::int32_t node;
    std::uint32_t stamp;  // slot is live only when stamp == stamp_ (no clearing per search)
    std::uint32_t closed;
    double g;
    double step_scale;  // 1, or 1 + clearance_penalty near the inflated region
  };
  // Step-cost factor of entering v (clearance preference).
  double stepScale(const Voxel& v) const;

  bool relocate(const Voxel& from, Voxel& to) const;
  bool projectGoal(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, Voxel& to) const;
  void setFrame();
  Slot* findSlot(const Voxel& v);
  Slot* findSlotLocal(const Voxel& local, std::int32_t key);
  void heapPush(std::int32_t n);
  std::int32_t heapPop();
  void siftUp(std::size_t i);
  void siftDown(std::size_t i);
  bool heapLess(std::int32_t a, std::int32_t b) const;
  void buildPath(std::int32_t last, AStarResult& result);

  const SlidingVoxelMap& map_;
  AStarConfig config_;
  std::unique_ptr<Node[]> nodes_;  // default-initialised: pages are touched only when used
  std::vector<std::int32_t> heap_;
  HugePageVector<Slot> table_;
  std::uint64_t table_mask_ = 0;
  int table_shift_ = 0;
  std::uint32_t stamp_ = 0;
  std::vector<Eigen::Vector3d> path_;
  std::vector<Voxel> relocation_offsets_;  // sorted by distance
  Voxel neighbour_[26];
  int neighbour_bit_[26];  // its bit in SlidingVoxelMap::blockedNeighbours
  double step_cost_[26];
  // Frame of the current search (setFrame): window origin and strides of keys and hash blocks.
  Voxel frame_origin_ = Voxel::Zero();
  std::int32_t key_stride_y_ = 0, key_stride_z_ = 0;
  std::int32_t block_stride_y_ = 0, block_stride_z_ = 0;
  std::int32_t neighbour_key_[26] = {};
};

}  // namespace loong::mapping
