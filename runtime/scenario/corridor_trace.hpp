// The corridors a trial flew through, decimated by distance flown: bounded memory for any trial
// length, for the campaign's overlay pictures (the SnapshotRing of trial_log.hpp keeps only the
// last cycles, for the failure pictures).
//
// Rule: a cycle's issued corridor is kept when it is the first one, or when the vehicle has
// flown at least `spacing` metres since the last kept one and the corridor differs from it.
// When `capacity` entries are held, every second one is dropped (entries 1, 3, 5, ... of the
// kept order, the first stays) and the spacing doubles, so the trace stays evenly spread over
// the whole flight. close() at the end of the trial adds the last corridor offered when it differs
// from the last one kept (the corridor at a failure), so the trace holds at most capacity + 1.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <vector>

#include "corridor/polytope.hpp"

namespace loong::scenario {

struct TracedCorridor {
  double time = 0.0;                                   // s, of the cycle
  double flown = 0.0;                                  // m, path length flown before it
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // true position after the cycle's step
  corridor::Polytope corridor;
};

class CorridorTrace {
 public:
  CorridorTrace() = default;
  CorridorTrace(double spacing, std::size_t capacity)
      : spacing_(spacing), capacity_(capacity < 2 ? 2 : capacity) {}

  // Offers one cycle's corridor (non-empty) flown `flown` metres into the trial; returns whether
  // it was kept. spacing <= 0 keeps none.
  bool offer(double time, double flown, const Eigen::Vector3d& position,
             const corridor::Polytope& c) {
    if (!(spacing_ > 0.0) || c.size() == 0) return false;
    last_.time = time, last_.flown = flown, last_.position = position;
    last_.corridor.faces = c.faces;  // keeps its capacity: no allocation once warm
    has_last_ = true;
    if (!items_.empty()) {
      const TracedCorridor& last = items_.back();
      if (flown < last.flown + spacing_ || same(last.corridor, c)) return false;
    }
    if (items_.size() >= capacity_) {
      std::size_t w = 1;
      for (std::size_t r = 2; r < items_.size(); r += 2) items_[w++] = std::move(items_[r]);
      items_.resize(w);
      spacing_ *= 2.0;
      if (flown < items_.back().flown + spacing_) return false;
    }
    items_.push_back({time, flown, position, c});
    return true;
  }

  // Adds the last corridor offered unless it equals the last one kept (call once, at the end).
  void close() {
    if (has_last_ && (items_.empty() || (items_.back().time != last_.time &&
                                         !same(items_.back().corridor, last_.corridor))))
      items_.push_back(last_);
    has_last_ = false;
  }

  const std::vector<TracedCorridor>& items() const { return items_; }
  double spacing() const { return spacing_; }  // current (after any doubling)
  std::size_t capacity() const { return capacity_; }

 private:
  static bool same(const corridor::Polytope& a, const corridor::Polytope& b) {
    if (a.size() != b.size()) return false;
    for (int i = 0; i < a.size(); ++i)
      if ((a.faces[i].a - b.faces[i].a).norm() > 1e-9 ||
          std::abs(a.faces[i].b - b.faces[i].b) > 1e-9)
        return false;
    return true;
  }
  double spacing_ = 0.0;
  std::size_t capacity_ = 64;
  std::vector<TracedCorridor> items_;
  TracedCorridor last_;  // the last corridor offered
  bool has_last_ = false;
};

}  // namespace loong::scenario
