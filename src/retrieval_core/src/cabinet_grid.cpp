#include "retrieval_core/cabinet_grid.h"

namespace retrieval_core {

CabinetGrid CabinetGrid::forCabinet(const Cabinet& cabinet, double resolution) {
  CabinetGrid g;
  g.resolution = resolution;
  // Round to the nearest whole cell so that 0.60 m at 1 cm is 60 cells, not 59 or 61.
  g.nx = static_cast<int>(std::lround(cabinet.depth / resolution));
  g.ny = static_cast<int>(std::lround(cabinet.width / resolution));
  g.nz = static_cast<int>(std::lround(cabinet.height / resolution));
  g.origin = Eigen::Vector3d(0.0, -0.5 * g.ny * resolution, 0.0);
  return g;
}

}  // namespace retrieval_core
