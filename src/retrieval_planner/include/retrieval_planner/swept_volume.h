// Swept volumes as voxel sets over the map's CabinetGrid (DESIGN.md §5): the robot's collision
// shapes, plus the held object when carrying, voxelised along a joint path that is subdivided until
// no key point of a shape (capsule ends and rims, box corners) moves more than half a cell between
// samples; a cell is marked when its centre lies within a sample's shape grown by half a cell plus
// how far the key points moved since the previous sample, so no cell the moving shape comes within
// half a cell of is skipped.
//
// ColumnMap is the 2-D view the search uses: per floor column, the lowest cell of the volume. An
// upright object standing on the floor meets the volume exactly when one of its footprint columns
// has that lowest cell below the object's top, so "is this object in V" becomes a footprint scan.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "retrieval_core/cabinet_grid.h"
#include "retrieval_core/ur5e_model.h"
#include "retrieval_core/voxel_set.h"
#include "retrieval_planner/cancel.h"
#include "retrieval_planner/collision_world.h"

namespace retrieval_planner {

using retrieval_core::CabinetGrid;
using retrieval_core::VoxelSet;

// Sweeps already made, by everything a sweep depends on: the builder's robot, cabinet pose and
// grid, the path, and the held object's shape, size and place in the grasp. A sweep is a pure
// function of those, so the cache changes no result. It saves the work where a run plans the same
// motion again: f_orp after every view, the search's problem at every attempt and FAS's what-if
// problems each plan their motions from scratch, and in the heaviest runs two thirds of the sweeps
// repeat one already made. Thread-safe; bounded by the cells it holds (emptied when a sweep would
// take it past `max_cells`).
class SweepCache {
 public:
  static constexpr size_t kDefaultMaxCells = size_t{16} << 20;  // 64 MB of cell indices
  explicit SweepCache(size_t max_cells = kDefaultMaxCells) : max_cells_(max_cells) {}

  bool find(const std::string& key, VoxelSet* cells) const;
  void insert(const std::string& key, const VoxelSet& cells);
  size_t entries() const;
  size_t cells() const;

 private:
  mutable std::mutex mutex_;
  std::unordered_map<std::string, VoxelSet> sweeps_;
  size_t max_cells_, cells_ = 0;
};

class SweptVolumeBuilder {
 public:
  // `cache` (optional, shared by the builders of a run) keeps the sweeps made for reuse.
  SweptVolumeBuilder(const retrieval_core::UR5eModel& robot, const retrieval_core::Cabinet& cabinet,
                     const CabinetGrid& grid, std::shared_ptr<SweepCache> cache = nullptr);
  const std::shared_ptr<SweepCache>& cache() const { return cache_; }

  // With a budget that asks to stop, the sweep ends early and `complete` (when given) is false.
  VoxelSet sweep(const JointPath& path, const HeldObject* held = nullptr, const Budget* budget = nullptr,
                 bool* complete = nullptr) const;
  // Cells of the robot (and held object) at one configuration.
  VoxelSet at(const JointVector& q, const HeldObject* held = nullptr) const;

 private:
  struct Sample;  // one configuration's shapes in the cabinet frame and their key points
  struct Marks;   // the cells marked so far, as flags plus the range they span
  Sample sample(const JointVector& q, const HeldObject* held) const;
  // Marks the cells whose centres lie within half a cell plus `slack` of the sample's shapes.
  void mark(const Sample& sample, Marks& marks, double slack = 0.0) const;
  void sweepSegment(const JointVector& a, const JointVector& b, const Sample& sa, const Sample& sb,
                    const HeldObject* held, int depth, Marks& marks) const;
  VoxelSet computeSweep(const JointPath& path, const HeldObject* held, const Budget* budget, bool* complete) const;
  // The cache key of a sweep by this builder: the bytes of all it depends on.
  std::string cacheKey(const JointPath& path, const HeldObject* held) const;

  const retrieval_core::UR5eModel& robot_;
  Eigen::Isometry3d base_to_cabinet_;
  CabinetGrid grid_;
  std::shared_ptr<SweepCache> cache_;
};

// Per floor column (i, j), the lowest k of a cell set; `none` where the column is empty.
class ColumnMap {
 public:
  static constexpr int16_t kNone = 32767;
  ColumnMap() = default;
  ColumnMap(const VoxelSet& cells, const CabinetGrid& grid);

  bool empty() const { return minz_.empty(); }
  int16_t lowest(uint32_t column) const { return minz_.empty() ? kNone : minz_[column]; }
  // True when some column of `columns` has a cell below `height_cells`.
  bool blocks(const std::vector<uint32_t>& columns, int height_cells) const;

 private:
  std::vector<int16_t> minz_;
};

}  // namespace retrieval_planner
