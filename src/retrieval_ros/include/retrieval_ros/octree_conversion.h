// Between an octomap::OcTree (free/occupied only, as fusion publishes it) and the three-state
// cabinet grid. ROS-free.
#pragma once

#include <octomap/OcTree.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "retrieval_core/world_model.h"

namespace retrieval_ros {

// Samples the tree at every cell of a grid over `cabinet` (at CabinetGrid::octreeCellCentre, where
// octomap_fusion::toOcTree puts it): occupied / free as the tree says, cells the tree does not know
// are unobserved. `tree_in_cabinet` maps the tree's frame into the cabinet frame (identity when
// the tree is kept in the cabinet frame).
retrieval_core::WorldModel worldModelFromOcTree(const octomap::OcTree& tree, const retrieval_core::Cabinet& cabinet,
                                                const Eigen::Isometry3d& tree_in_cabinet, double resolution);

// A tree in the cabinet frame holding the map's free and occupied cells (unobserved cells absent).
// Cells go where worldModelFromOcTree reads them (CabinetGrid::octreeCellCentre).
std::unique_ptr<octomap::OcTree> ocTreeFromWorldModel(const retrieval_core::WorldModel& map);

// A binary tree from retrieval_msgs/Octomap.data: the bare node stream of writeBinaryData (as
// octomap_msgs::binaryMapToMsg fills it) or a whole writeBinary file; nullptr with `error` set when
// the bytes are not a tree or `resolution` lies outside [kMinTreeResolution, kMaxTreeResolution].
// Empty bytes are an empty tree (fusion publishes them before its first capture and after ~reset).
constexpr double kMinTreeResolution = 1e-3, kMaxTreeResolution = 1.0;  // m
std::unique_ptr<octomap::OcTree> readBinaryTree(const std::string& bytes, double resolution, std::string* error);

}  // namespace retrieval_ros
