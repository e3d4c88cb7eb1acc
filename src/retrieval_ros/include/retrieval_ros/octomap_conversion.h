// Fusion's map messages (/octomap_binary, /detected_objects) <-> the world model, with the checks
// every reader makes: the frame is one the cabinet is known in, the tree is a binary OcTree.
#pragma once

#include <ros/time.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "retrieval_core/world_model.h"
#include "retrieval_msgs/DetectedObjectArray.h"
#include "retrieval_msgs/Octomap.h"

namespace retrieval_ros {

// Where the map's frames are: the cabinet (from /cabinet) and its frame, and the fixed frame it
// stands in (base_link is the same frame here).
struct MapFrames {
  retrieval_core::Cabinet cabinet;
  std::string cabinet_frame = "cabinet";
  std::string world_frame = "world";
};

// The pose of `frame` in the cabinet frame: identity for the cabinet frame (or no frame), the
// cabinet pose's inverse for the world frame or base_link; false with `error` for other frames.
bool frameInCabinet(const std::string& frame, const MapFrames& frames, Eigen::Isometry3d* in_cabinet,
                    std::string* error);

// /octomap_binary as a world model over the cabinet at `resolution` (no objects); false with
// `error` (and `map` untouched) for a frame it cannot place, a tree that is not a binary OcTree, or
// bytes that are not one.
bool worldModelFromOctomapMsg(const retrieval_msgs::Octomap& msg, const MapFrames& frames, double resolution,
                              retrieval_core::WorldModel* map, std::string* error);
// The same with the objects of /detected_objects, which must be in the map's frame.
bool worldModelFromMapMsgs(const retrieval_msgs::Octomap& octomap, const retrieval_msgs::DetectedObjectArray& objects,
                           const MapFrames& frames, double resolution, retrieval_core::WorldModel* map,
                           std::string* error);

// A binary OcTree message of a tree's writeBinaryData bytes.
retrieval_msgs::Octomap toOctomapMsg(std::vector<int8_t> data, double resolution, const std::string& frame,
                                     const ros::Time& stamp);

}  // namespace retrieval_ros
