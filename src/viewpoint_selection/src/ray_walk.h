// The scoring loop of RayScorer (internal to the package): 3-D DDA over a byte code grid padded
// with stop cells, counting cells once per pose. Distances are fixed point (2^-32 m), so integer
// compares and adds make every walk exact, whatever order or interleaving the rays run in.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace viewpoint_selection {
namespace ray_walk {

// Per-cell code: one byte decides count / pass / stop. A cell to count that a ray of the current
// pose already counted holds that pose's stamp (kFirstStamp and up, in pose order), so "counted
// once per pose" needs neither a visited set nor an undo pass. kPass and kStop lie above every
// stamp: "still to count" is code < stamp, and stamping is code = max(code, stamp), which leaves
// pass and stop cells as they are.
enum Code : uint8_t { kCount = 0, kFirstStamp = 1, kLastStamp = 253, kPass = 254, kStop = 255 };

// A ray at its current (not yet visited) cell.
struct Ray {
  uint8_t* p;              // the cell's code
  int64_t tx, ty, tz;      // distance to the next boundary along each axis
  int64_t dx, dy, dz;      // distance between boundaries along each axis
  int64_t sx, sy, sz;      // code offset of a step across each axis
};

// Walks r to its first stop cell (and, kBounded, no farther than t_end), stamping the cells it
// visits; returns how many it counted. Branches choose the axis (with speculation the loop-carried
// chain is one add); counting and stamping are branch-free, since whether a neighbouring ray
// already counted a cell is unpredictable near the camera.
template <bool kBounded>
size_t walk(Ray r, uint8_t stamp, int64_t t_end = 0) {
  size_t counted = 0;
  uint8_t* p = r.p;
  int64_t tx = r.tx, ty = r.ty, tz = r.tz;
  while (true) {
    const uint8_t k = *p;
    if (k == kStop) return counted;
    counted += k < stamp;
    *p = std::max(k, stamp);
    if (kBounded && std::min(tx, std::min(ty, tz)) > t_end) return counted;
    // The nearest boundary; ties cross x, then y, then z.
    if (tx <= ty) {
      if (tx <= tz) {
        p += r.sx;
        tx += r.dx;
        continue;
      }
    } else if (ty <= tz) {
      p += r.sy;
      ty += r.dy;
      continue;
    }
    p += r.sz;
    tz += r.dz;
  }
}

// walk<false> of every ray, four at a time with AVX2 when `vectorised` (see ray_walk.cpp), one
// after the other otherwise; the same count either way.
size_t walkAll(const std::vector<Ray>& rays, uint8_t stamp, bool vectorised);

// Whether this CPU runs the AVX2 walk.
bool cpuHasAvx2();

}  // namespace ray_walk
}  // namespace viewpoint_selection
