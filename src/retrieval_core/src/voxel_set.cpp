#include "retrieval_core/voxel_set.h"

#include <algorithm>
#include <iterator>

namespace retrieval_core {

VoxelSet::VoxelSet(std::vector<uint32_t> cells) : cells_(std::move(cells)) {
  // Most producers (sweeps, grid scans) hand over sorted lists: check before sorting.
  if (!std::is_sorted(cells_.begin(), cells_.end())) std::sort(cells_.begin(), cells_.end());
  cells_.erase(std::unique(cells_.begin(), cells_.end()), cells_.end());
}

bool VoxelSet::contains(uint32_t cell) const { return std::binary_search(cells_.begin(), cells_.end(), cell); }

bool VoxelSet::intersects(const VoxelSet& other) const {
  auto a = cells_.begin(), b = other.cells_.begin();
  while (a != cells_.end() && b != other.cells_.end()) {
    if (*a == *b) return true;
    if (*a < *b) a = std::lower_bound(a, cells_.end(), *b);
    else b = std::lower_bound(b, other.cells_.end(), *a);
  }
  return false;
}

size_t VoxelSet::intersectionSize(const VoxelSet& other) const {
  size_t n = 0;
  auto a = cells_.begin(), b = other.cells_.begin();
  while (a != cells_.end() && b != other.cells_.end()) {
    if (*a == *b) { ++n; ++a; ++b; }
    else if (*a < *b) ++a;
    else ++b;
  }
  return n;
}

VoxelSet VoxelSet::unionWith(const VoxelSet& other) const {
  VoxelSet out;
  std::set_union(cells_.begin(), cells_.end(), other.cells_.begin(), other.cells_.end(), std::back_inserter(out.cells_));
  return out;
}

VoxelSet VoxelSet::intersectionWith(const VoxelSet& other) const {
  VoxelSet out;
  std::set_intersection(cells_.begin(), cells_.end(), other.cells_.begin(), other.cells_.end(),
                        std::back_inserter(out.cells_));
  return out;
}

VoxelSet VoxelSet::minus(const VoxelSet& other) const {
  VoxelSet out;
  std::set_difference(cells_.begin(), cells_.end(), other.cells_.begin(), other.cells_.end(),
                      std::back_inserter(out.cells_));
  return out;
}

}  // namespace retrieval_core
