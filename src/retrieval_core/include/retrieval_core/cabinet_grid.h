// The voxel grid over the cabinet's inner box, in the cabinet frame. Cell (0,0,0) has its corner at
// (0, -width/2, 0); linear index = (k * ny + j) * nx + i.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "retrieval_core/scene.h"

namespace retrieval_core {

struct CabinetGrid {
  double resolution = 0.01;
  int nx = 0, ny = 0, nz = 0;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // corner of cell (0,0,0), cabinet frame

  static CabinetGrid forCabinet(const Cabinet& cabinet, double resolution);

  size_t size() const { return static_cast<size_t>(nx) * ny * nz; }
  bool inside(int i, int j, int k) const { return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz; }
  bool inside(const Eigen::Vector3i& c) const { return inside(c.x(), c.y(), c.z()); }
  uint32_t linear(int i, int j, int k) const { return static_cast<uint32_t>((static_cast<size_t>(k) * ny + j) * nx + i); }
  uint32_t linear(const Eigen::Vector3i& c) const { return linear(c.x(), c.y(), c.z()); }
  Eigen::Vector3i cell(uint32_t index) const {
    return {static_cast<int>(index % nx), static_cast<int>((index / nx) % ny), static_cast<int>(index / (static_cast<size_t>(nx) * ny))};
  }
  // Cell holding a cabinet-frame point (may lie outside the grid: check inside()).
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const {
    Eigen::Vector3d r = (p - origin) / resolution;
    return {static_cast<int>(std::floor(r.x())), static_cast<int>(std::floor(r.y())), static_cast<int>(std::floor(r.z()))};
  }
  Eigen::Vector3d centre(int i, int j, int k) const { return origin + resolution * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5); }
  Eigen::Vector3d centre(uint32_t index) const { Eigen::Vector3i c = cell(index); return centre(c.x(), c.y(), c.z()); }

  // Where cell `index` lives in an octomap::OcTree of the same resolution kept in the cabinet
  // frame: the centre of the octree cell that is this cell shifted by the grid's offset from the
  // octree's key lattice, rounded to whole cells. The cell centres themselves lie on octree cell
  // borders whenever the origin is an odd multiple of half a cell (an odd number of cells across
  // the width), where two grid cells would share one octree cell; these points never do, so the
  // export and the import (octomap_fusion, viewpoint_selection) map cells one to one. For a grid
  // on the lattice (origin a multiple of the resolution) this is the cell's own centre.
  Eigen::Vector3d octreeCellCentre(uint32_t index) const {
    const Eigen::Vector3d shift = (origin / resolution).array().round();
    return resolution * (shift + cell(index).cast<double>() + Eigen::Vector3d::Constant(0.5));
  }
};

}  // namespace retrieval_core
