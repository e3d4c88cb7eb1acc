#include "retrieval_ros/octomap_conversion.h"

#include "retrieval_ros/object_conversion.h"
#include "retrieval_ros/octree_conversion.h"

namespace retrieval_ros {

bool frameInCabinet(const std::string& frame, const MapFrames& frames, Eigen::Isometry3d* in_cabinet,
                    std::string* error) {
  if (frame == frames.world_frame || frame == "base_link") {
    *in_cabinet = frames.cabinet.pose().inverse();
    return true;
  }
  if (frame.empty() || frame == frames.cabinet_frame) {
    *in_cabinet = Eigen::Isometry3d::Identity();
    return true;
  }
  *error = "frame '" + frame + "' is neither the cabinet frame '" + frames.cabinet_frame + "' nor '" +
           frames.world_frame + "'";
  return false;
}

bool worldModelFromOctomapMsg(const retrieval_msgs::Octomap& msg, const MapFrames& frames, double resolution,
                              retrieval_core::WorldModel* map, std::string* error) {
  Eigen::Isometry3d tree_in_cabinet;
  if (!frameInCabinet(msg.header.frame_id, frames, &tree_in_cabinet, error)) {
    *error = "octomap " + *error;
    return false;
  }
  if (!msg.binary || (msg.id != "OcTree" && !msg.id.empty())) {
    *error =
        "octomap must be a binary OcTree (got id '" + msg.id + "', binary " + (msg.binary ? "true" : "false") + ")";
    return false;
  }
  const auto tree = readBinaryTree(std::string(msg.data.begin(), msg.data.end()), msg.resolution, error);
  if (!tree) return false;
  *map = worldModelFromOcTree(*tree, frames.cabinet, tree_in_cabinet, resolution);
  return true;
}

bool worldModelFromMapMsgs(const retrieval_msgs::Octomap& octomap, const retrieval_msgs::DetectedObjectArray& objects,
                           const MapFrames& frames, double resolution, retrieval_core::WorldModel* map,
                           std::string* error) {
  if (objects.header.frame_id != octomap.header.frame_id) {
    *error = "/detected_objects frame '" + objects.header.frame_id + "' differs from the map's '" +
             octomap.header.frame_id + "'";
    return false;
  }
  retrieval_core::WorldModel out;
  if (!worldModelFromOctomapMsg(octomap, frames, resolution, &out, error)) return false;
  Eigen::Isometry3d objects_in_cabinet;
  frameInCabinet(objects.header.frame_id, frames, &objects_in_cabinet, error);  // the map's frame: known
  if (!fromDetectedObjectArray(objects, objects_in_cabinet, &out.objects, error, &out.glimpses)) return false;
  *map = std::move(out);
  return true;
}

retrieval_msgs::Octomap toOctomapMsg(std::vector<int8_t> data, double resolution, const std::string& frame,
                                     const ros::Time& stamp) {
  retrieval_msgs::Octomap msg;
  msg.header.frame_id = frame;
  msg.header.stamp = stamp;
  msg.binary = true;
  msg.id = "OcTree";
  msg.resolution = resolution;
  msg.data = std::move(data);
  return msg;
}

}  // namespace retrieval_ros
