// The robot's knowledge of the cabinet: one of three states per cell of the cabinet grid
// (unobserved, free, occupied) plus the objects found so far. Unobserved is an obstacle for every
// planner and every motion (paper §III). Occupancy is kept as log-odds per cell so that fusion
// (octomap_fusion) can integrate hits and misses the way OctoMap does; the state is derived from it.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "retrieval_core/cabinet_grid.h"
#include "retrieval_core/scene.h"
#include "retrieval_core/voxel_set.h"

namespace retrieval_core {

enum class CellState : uint8_t { kUnobserved = 0, kFree = 1, kOccupied = 2 };

// Log-odds parameters, with octomap_server's names and defaults.
struct OccupancyParams {
  double prob_hit = 0.7;
  double prob_miss = 0.4;
  double clamping_thres_min = 0.12;
  double clamping_thres_max = 0.97;
  double occupancy_thres = 0.5;
};

// One object as perception knows it: its label, class, the primitive fitted to its points (in the
// cabinet frame; `model.name` is the detector's name for it) and how much of it has been seen.
struct ObjectEstimate {
  int label = 0;
  SceneObject model;
  double seen_fraction = 0.0;  // 0..1: share of the fitted surface covered by observed points
  size_t num_points = 0;
};

class WorldModel {
 public:
  WorldModel() = default;
  WorldModel(const Cabinet& cabinet, double resolution, const OccupancyParams& params = {});

  // A fully observed map of a known scene: object cells occupied, the rest free (planner tests,
  // the oracle, `--observation true` benchmarks). Objects are listed with seen_fraction 1.
  static WorldModel fromScene(const Scene& scene, double resolution);

  const Cabinet& cabinet() const { return cabinet_; }
  const CabinetGrid& grid() const { return grid_; }
  const OccupancyParams& params() const { return params_; }

  CellState state(uint32_t cell) const { return static_cast<CellState>(state_[cell]); }
  // State at a cabinet-frame point; points outside the grid report kOccupied (walls, outside).
  CellState stateAt(const Eigen::Vector3d& p_cabinet) const;
  float logOdds(uint32_t cell) const { return log_odds_[cell]; }

  // Probabilistic updates with clamping (octomap semantics).
  void integrateHit(uint32_t cell);
  void integrateMiss(uint32_t cell);
  // Direct writes (placing a fitted model, clearing a picked object, tests).
  void setState(uint32_t cell, CellState state);
  void clear();  // everything unobserved

  size_t count(CellState state) const;
  VoxelSet cellsInState(CellState state) const;
  VoxelSet cellsInState(CellState state, const VoxelSet& among) const;

  // Coverage phi (paper Eq. 1): observed cells / all cells, of the whole cabinet, of a set of cells,
  // or of an axis-aligned cabinet-frame box (cells whose centres lie inside it). 1 for an empty region.
  double coverage() const;
  double coverage(const VoxelSet& region) const;
  double coverage(const Eigen::Vector3d& box_min, const Eigen::Vector3d& box_max) const;

  // Cells whose centres lie inside an object's primitive (cabinet frame), grown by `margin`.
  VoxelSet objectCells(const SceneObject& object, double margin = 0.0) const;
  // Per cell, 1 when its centre lies inside some listed object's primitive grown by `margin`.
  std::vector<uint8_t> objectMask(double margin) const;
  // Whether the box of `cell` and the object's primitive overlap (touching is not overlapping).
  bool cellMeets(uint32_t cell, const SceneObject& object) const;
  // Per cell, 1 when it is unknown space: what planners treat as an obstacle and sensing tries to
  // uncover. That is an unobserved cell that
  //  - no listed object crosses (centre within half a cell of its primitive): the inside of an
  //    object is never observed, such a cell is the object's whatever its state;
  //  - has no observed free cell below it in its column: every object stands on the floor, as a
  //    prism of its footprint, so it fills its columns from the floor up, and a free cell at some
  //    height leaves no object above it there;
  //  - lies in a 6-connected pocket of such cells of at least kMinHiddenObjectVolume: a smaller
  //    pocket among observed cells cannot hide an object (the smallest YCB-like class we know is
  //    about 170 cm^3), e.g. the few cells in the shadow of a box's top edge no view reaches;
  //  - and whose floor cells (an object stands on the floor) cover a square of columns that every
  //    footprint kMinHiddenObjectWidth across covers (the thinnest class we know, the gelatin box,
  //    is 3 cm): a thinner pocket cannot hide an object either, e.g. the sliver between the back of
  //    a thin box and the free space behind it, where a finger of its grasp goes.
  static constexpr double kMinHiddenObjectVolume = 1e-4;  // m^3 (100 cm^3)
  static constexpr double kMinHiddenObjectWidth = 0.03;   // m
  std::vector<uint8_t> unknownSpaceMask() const;

  std::vector<ObjectEstimate> objects;
  // Objects glimpsed but seen too little to be listed (fusion: the target below its seen fraction or
  // its count of points). Nothing plans with them; IAS looks at them next.
  std::vector<ObjectEstimate> glimpses;

 private:
  void refreshState(uint32_t cell);
  bool holdsBlock(const std::vector<uint32_t>& pocket, int block, std::vector<uint8_t>* columns) const;

  Cabinet cabinet_;
  CabinetGrid grid_;
  OccupancyParams params_;
  float hit_ = 0.f, miss_ = 0.f, clamp_min_ = 0.f, clamp_max_ = 0.f, occ_thres_ = 0.f;
  std::vector<float> log_odds_;   // NaN = never observed
  std::vector<uint8_t> state_;    // CellState, kept in step with log_odds_
};

}  // namespace retrieval_core
