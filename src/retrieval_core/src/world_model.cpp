#include "retrieval_core/world_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace retrieval_core {

namespace {
float logit(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }
constexpr float kNever = std::numeric_limits<float>::quiet_NaN();
}  // namespace

WorldModel::WorldModel(const Cabinet& cabinet, double resolution, const OccupancyParams& params)
    : cabinet_(cabinet), grid_(CabinetGrid::forCabinet(cabinet, resolution)), params_(params) {
  hit_ = logit(params.prob_hit);
  miss_ = logit(params.prob_miss);
  clamp_min_ = logit(params.clamping_thres_min);
  clamp_max_ = logit(params.clamping_thres_max);
  occ_thres_ = logit(params.occupancy_thres);
  log_odds_.assign(grid_.size(), kNever);
  state_.assign(grid_.size(), static_cast<uint8_t>(CellState::kUnobserved));
}

WorldModel WorldModel::fromScene(const Scene& scene, double resolution) {
  WorldModel m(scene.cabinet, resolution);
  for (uint32_t c = 0; c < m.grid_.size(); ++c) m.setState(c, CellState::kFree);
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    // Named: a range-for over a temporary's member reference would dangle.
    const VoxelSet cells = m.objectCells(scene.objects[i]);
    for (uint32_t c : cells.cells()) m.setState(c, CellState::kOccupied);
    ObjectEstimate e;
    e.label = Scene::labelOf(i);
    e.model = scene.objects[i];
    e.seen_fraction = 1.0;
    m.objects.push_back(e);
  }
  return m;
}

CellState WorldModel::stateAt(const Eigen::Vector3d& p) const {
  const Eigen::Vector3i c = grid_.cellOf(p);
  return grid_.inside(c) ? state(grid_.linear(c)) : CellState::kOccupied;
}

void WorldModel::refreshState(uint32_t cell) {
  const float l = log_odds_[cell];
  state_[cell] = static_cast<uint8_t>(std::isnan(l) ? CellState::kUnobserved
                                      : l > occ_thres_ ? CellState::kOccupied
                                                       : CellState::kFree);
}

void WorldModel::integrateHit(uint32_t cell) {
  const float l = std::isnan(log_odds_[cell]) ? 0.f : log_odds_[cell];
  log_odds_[cell] = std::min(l + hit_, clamp_max_);
  refreshState(cell);
}

void WorldModel::integrateMiss(uint32_t cell) {
  const float l = std::isnan(log_odds_[cell]) ? 0.f : log_odds_[cell];
  log_odds_[cell] = std::max(l + miss_, clamp_min_);
  refreshState(cell);
}

void WorldModel::setState(uint32_t cell, CellState s) {
  log_odds_[cell] = s == CellState::kUnobserved ? kNever : s == CellState::kOccupied ? clamp_max_ : clamp_min_;
  state_[cell] = static_cast<uint8_t>(s);
}

void WorldModel::clear() {
  std::fill(log_odds_.begin(), log_odds_.end(), kNever);
  std::fill(state_.begin(), state_.end(), static_cast<uint8_t>(CellState::kUnobserved));
  objects.clear();
}

size_t WorldModel::count(CellState s) const {
  return static_cast<size_t>(std::count(state_.begin(), state_.end(), static_cast<uint8_t>(s)));
}

VoxelSet WorldModel::cellsInState(CellState s) const {
  std::vector<uint32_t> out;
  for (uint32_t c = 0; c < state_.size(); ++c)
    if (state_[c] == static_cast<uint8_t>(s)) out.push_back(c);
  return VoxelSet(std::move(out));
}

VoxelSet WorldModel::cellsInState(CellState s, const VoxelSet& among) const {
  std::vector<uint32_t> out;
  for (uint32_t c : among.cells())
    if (state_[c] == static_cast<uint8_t>(s)) out.push_back(c);
  return VoxelSet(std::move(out));
}

double WorldModel::coverage() const {
  if (state_.empty()) return 1.0;
  return 1.0 - static_cast<double>(count(CellState::kUnobserved)) / static_cast<double>(state_.size());
}

double WorldModel::coverage(const VoxelSet& region) const {
  if (region.empty()) return 1.0;
  size_t seen = 0;
  for (uint32_t c : region.cells()) seen += state_[c] != static_cast<uint8_t>(CellState::kUnobserved);
  return static_cast<double>(seen) / static_cast<double>(region.size());
}

double WorldModel::coverage(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const {
  size_t seen = 0, all = 0;
  // Cells whose centres lie in [lo, hi]: centre = origin + res * (i + 0.5).
  auto first = [&](double v, double o) { return static_cast<int>(std::ceil((v - o) / grid_.resolution - 0.5)); };
  auto last = [&](double v, double o) { return static_cast<int>(std::floor((v - o) / grid_.resolution - 0.5)); };
  const int i0 = std::max(0, first(lo.x(), grid_.origin.x())), i1 = std::min(grid_.nx - 1, last(hi.x(), grid_.origin.x()));
  const int j0 = std::max(0, first(lo.y(), grid_.origin.y())), j1 = std::min(grid_.ny - 1, last(hi.y(), grid_.origin.y()));
  const int k0 = std::max(0, first(lo.z(), grid_.origin.z())), k1 = std::min(grid_.nz - 1, last(hi.z(), grid_.origin.z()));
  for (int k = k0; k <= k1; ++k)
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        ++all;
        seen += state_[grid_.linear(i, j, k)] != static_cast<uint8_t>(CellState::kUnobserved);
      }
  return all == 0 ? 1.0 : static_cast<double>(seen) / static_cast<double>(all);
}

VoxelSet WorldModel::objectCells(const SceneObject& o, double margin) const {
  std::vector<uint32_t> out;
  const double r = o.footprintRadius() + margin;
  const Eigen::Vector3i lo = grid_.cellOf(Eigen::Vector3d(o.pose.x - r, o.pose.y - r, 0.0));
  const Eigen::Vector3i hi = grid_.cellOf(Eigen::Vector3d(o.pose.x + r, o.pose.y + r, o.height() + margin));
  for (int k = std::max(0, lo.z()); k <= std::min(grid_.nz - 1, hi.z()); ++k)
    for (int j = std::max(0, lo.y()); j <= std::min(grid_.ny - 1, hi.y()); ++j)
      for (int i = std::max(0, lo.x()); i <= std::min(grid_.nx - 1, hi.x()); ++i) {
        const Eigen::Vector3d c = grid_.centre(i, j, k);
        if (c.z() <= o.height() + margin && o.footprintContains(c.x(), c.y(), margin)) out.push_back(grid_.linear(i, j, k));
      }
  return VoxelSet(std::move(out));
}

bool WorldModel::cellMeets(uint32_t cell, const SceneObject& o) const {
  const double half = 0.5 * grid_.resolution;
  const Eigen::Vector3d c = grid_.centre(cell);
  if (c.z() - half >= o.height()) return false;
  const double dx = c.x() - o.pose.x, dy = c.y() - o.pose.y;
  if (o.shape == ShapeType::kCylinder) {
    const double qx = std::max(std::abs(dx) - half, 0.0), qy = std::max(std::abs(dy) - half, 0.0);
    return std::hypot(qx, qy) < o.radius();
  }
  // Separating axes of a square and a rectangle: the cabinet's x and y, the box's own two.
  const double cs = std::abs(std::cos(o.pose.yaw)), sn = std::abs(std::sin(o.pose.yaw));
  const double hx = 0.5 * o.size.x(), hy = 0.5 * o.size.y();
  if (std::abs(dx) >= half + hx * cs + hy * sn || std::abs(dy) >= half + hx * sn + hy * cs) return false;
  const double lx = std::cos(o.pose.yaw) * dx + std::sin(o.pose.yaw) * dy;
  const double ly = -std::sin(o.pose.yaw) * dx + std::cos(o.pose.yaw) * dy;
  const double square = half * (cs + sn);  // the square's half extent along either box axis
  return std::abs(lx) < hx + square && std::abs(ly) < hy + square;
}

std::vector<uint8_t> WorldModel::objectMask(double margin) const {
  std::vector<uint8_t> mask(grid_.size(), 0);
  for (const ObjectEstimate& e : objects) {
    const VoxelSet cells = objectCells(e.model, margin);
    for (uint32_t cell : cells.cells()) mask[cell] = 1;
  }
  return mask;
}

namespace {

// The side, in columns, of a square block of columns whose centres every footprint of width
// WorldModel::kMinHiddenObjectWidth covers wherever it stands: such a footprint holds a disc of that
// diameter, the disc's centre lies within half a cell diagonal of a point that n x n column centres
// surround within (n - 1) half diagonals, so n half diagonals may reach the disc's radius. 1 (no
// test) on grids too coarse for the width.
int hiddenObjectBlock(double resolution) {
  return std::max(1, static_cast<int>(std::floor(WorldModel::kMinHiddenObjectWidth / (std::sqrt(2.0) * resolution))));
}

}  // namespace

// Whether the pocket's floor columns (those whose lowest cell is in it: an object stands on the
// floor) hold a block x block square. `columns` is a zeroed scratch per floor column, left zeroed.
bool WorldModel::holdsBlock(const std::vector<uint32_t>& pocket, int block, std::vector<uint8_t>* columns) const {
  if (block <= 1) return true;
  const uint32_t layer = static_cast<uint32_t>(grid_.nx) * static_cast<uint32_t>(grid_.ny);
  std::vector<uint32_t> floor;
  for (uint32_t idx : pocket)
    if (idx < layer) floor.push_back(idx);
  for (uint32_t col : floor) (*columns)[col] = 1;
  bool found = false;
  for (size_t f = 0; f < floor.size() && !found; ++f) {  // each floor column as a block's low corner
    const int i0 = static_cast<int>(floor[f] % grid_.nx), j0 = static_cast<int>(floor[f] / grid_.nx);
    if (i0 + block > grid_.nx || j0 + block > grid_.ny) continue;
    bool full = true;
    for (int j = j0; j < j0 + block && full; ++j)
      for (int i = i0; i < i0 + block && full; ++i) full = (*columns)[static_cast<size_t>(j) * grid_.nx + i] != 0;
    found = full;
  }
  for (uint32_t col : floor) (*columns)[col] = 0;
  return found;
}

std::vector<uint8_t> WorldModel::unknownSpaceMask() const {
  std::vector<uint8_t> unknown = objectMask(0.5 * grid_.resolution);  // 1 = the object's, for now
  for (uint32_t c = 0; c < grid_.size(); ++c) unknown[c] = state(c) == CellState::kUnobserved && !unknown[c] ? 2 : 0;
  // Objects stand on the floor: a cell above an observed free cell of its column is in no object.
  for (int x = 0; x < grid_.nx; ++x)
    for (int y = 0; y < grid_.ny; ++y) {
      bool free_below = false;
      for (int z = 0; z < grid_.nz; ++z) {
        const uint32_t idx = grid_.linear(x, y, z);
        if (free_below) unknown[idx] = 0;
        free_below = free_below || state(idx) == CellState::kFree;
      }
    }
  // Region growing over the candidates (2); pockets too small or too thin to hide an object drop
  // out (0).
  const double cell_volume = grid_.resolution * grid_.resolution * grid_.resolution;
  const size_t min_cells = static_cast<size_t>(std::ceil(kMinHiddenObjectVolume / cell_volume));
  const int block = hiddenObjectBlock(grid_.resolution);
  std::vector<uint8_t> floor_columns(static_cast<size_t>(grid_.nx) * grid_.ny, 0);
  static const int nb[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<uint32_t> pocket, stack;
  for (uint32_t start = 0; start < grid_.size(); ++start) {
    if (unknown[start] != 2) continue;
    pocket.assign(1, start);
    stack.assign(1, start);
    unknown[start] = 3;  // visited
    while (!stack.empty()) {
      const Eigen::Vector3i c = grid_.cell(stack.back());
      stack.pop_back();
      for (const auto& d : nb) {
        const Eigen::Vector3i n(c.x() + d[0], c.y() + d[1], c.z() + d[2]);
        if (!grid_.inside(n)) continue;
        const uint32_t idx = grid_.linear(n);
        if (unknown[idx] != 2) continue;
        unknown[idx] = 3;
        pocket.push_back(idx);
        stack.push_back(idx);
      }
    }
    const uint8_t verdict = pocket.size() >= min_cells && holdsBlock(pocket, block, &floor_columns) ? 1 : 0;
    for (uint32_t idx : pocket) unknown[idx] = verdict;
  }
  return unknown;
}

}  // namespace retrieval_core
