// The port the sensing loops (IAS, DIAS, pi_rs) and the retrieval pipeline choose views through.
// ROS-free. ViewpointSelector implements it in-process (benchmark, tests); the retrieval server
// binds it to the viewpoint_selection nodelet's ~select_viewpoint, so that the shipped nodelet,
// with its parameters, is the one that decides.
#pragma once

#include <string>
#include <vector>

#include "retrieval_core/types.h"
#include "retrieval_core/voxel_set.h"
#include "retrieval_core/world_model.h"
#include "viewpoint_selection/frontiers.h"
#include "viewpoint_selection/viewpoint.h"

namespace viewpoint_selection {

struct Selection {
  bool ok = false;
  Viewpoint best;                      // valid when ok
  std::vector<Viewpoint> candidates;   // every feasible candidate with its gain, sampling order
  std::vector<CellCluster> frontiers;  // coverage mode: the frontier clusters used as foci
  std::string message;                 // why not ok, or a one-line summary
};

class ViewpointSource {
 public:
  virtual ~ViewpointSource() = default;
  // Coverage mode: the view reaching most unobserved cells of the whole cabinet.
  virtual Selection selectCoverage(const retrieval_core::WorldModel& map,
                                   const retrieval_core::JointVector& current) = 0;
  // Region mode: the view reaching most unobserved cells of `region` (cells of map's grid).
  virtual Selection selectRegion(const retrieval_core::WorldModel& map, const retrieval_core::VoxelSet& region,
                                 const retrieval_core::JointVector& current) = 0;
  // A view the arm could not reach (no route to it): the selections that follow skip every
  // candidate whose camera stands within the selector's refused radius of its camera. A refused
  // view's neighbours need the arm in nearly the same place, and choosing them one after another
  // used up the retries (generated paper scene small 83, selector seed 1: three refused views deep
  // in the cabinet, 6-12 cm apart, and the goal ended target_not_found).
  virtual void refuse(const Viewpoint& view) = 0;
};

}  // namespace viewpoint_selection
