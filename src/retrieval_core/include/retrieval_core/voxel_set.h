// A set of grid cells (linear indices of one CabinetGrid), kept sorted and unique, so that swept
// volume questions inside the search ("is this object in V", "does this placement intrude") are
// set operations rather than geometry calls.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace retrieval_core {

class VoxelSet {
 public:
  VoxelSet() = default;
  // Takes any list of indices; sorts and removes duplicates.
  explicit VoxelSet(std::vector<uint32_t> cells);

  size_t size() const { return cells_.size(); }
  bool empty() const { return cells_.empty(); }
  const std::vector<uint32_t>& cells() const { return cells_; }
  bool contains(uint32_t cell) const;

  bool intersects(const VoxelSet& other) const;
  size_t intersectionSize(const VoxelSet& other) const;
  VoxelSet unionWith(const VoxelSet& other) const;
  VoxelSet intersectionWith(const VoxelSet& other) const;
  VoxelSet minus(const VoxelSet& other) const;

  bool operator==(const VoxelSet& other) const { return cells_ == other.cells_; }

 private:
  std::vector<uint32_t> cells_;
};

}  // namespace retrieval_core
