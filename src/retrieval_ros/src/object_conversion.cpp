#include "retrieval_ros/object_conversion.h"

#include <cmath>

#include "retrieval_ros/pose_conversion.h"

namespace retrieval_ros {

namespace {

std::vector<retrieval_msgs::DetectedObject> toMsgs(const std::vector<retrieval_core::ObjectEstimate>& objects) {
  std::vector<retrieval_msgs::DetectedObject> out;
  out.reserve(objects.size());
  for (const auto& e : objects) {
    retrieval_msgs::DetectedObject o;
    o.label = static_cast<uint32_t>(e.label);
    o.name = e.model.name;
    o.object_class = e.model.cls;
    o.shape = retrieval_core::shapeName(e.model.shape);
    o.pose.position.x = e.model.pose.x;
    o.pose.position.y = e.model.pose.y;
    o.pose.orientation = yawToQuaternion(e.model.pose.yaw);
    o.size.x = e.model.size.x();
    o.size.y = e.model.size.y();
    o.size.z = e.model.size.z();
    o.seen_fraction = e.seen_fraction;
    o.num_points = static_cast<uint32_t>(e.num_points);
    o.is_target = e.model.target;
    out.push_back(o);
  }
  return out;
}

bool fromMsgs(const std::vector<retrieval_msgs::DetectedObject>& msgs, const Eigen::Isometry3d& msg_in_cabinet,
              std::vector<retrieval_core::ObjectEstimate>* objects, std::string* error) {
  std::vector<retrieval_core::ObjectEstimate> out;
  const double frame_yaw = std::atan2(msg_in_cabinet.linear()(1, 0), msg_in_cabinet.linear()(0, 0));
  for (const auto& o : msgs) {
    retrieval_core::ObjectEstimate e;
    e.label = static_cast<int>(o.label);
    e.model.name = o.name;
    e.model.cls = o.object_class;
    if (o.shape == "box") {
      e.model.shape = retrieval_core::ShapeType::kBox;
    } else if (o.shape == "cylinder") {
      e.model.shape = retrieval_core::ShapeType::kCylinder;
    } else {
      *error = "/detected_objects: object " + std::to_string(o.label) + " has unknown shape '" + o.shape + "'";
      return false;
    }
    e.model.size = Eigen::Vector3d(o.size.x, o.size.y, o.size.z);
    const Eigen::Vector3d p = msg_in_cabinet * Eigen::Vector3d(o.pose.position.x, o.pose.position.y, 0.0);
    e.model.pose = {p.x(), p.y(), quaternionToYaw(o.pose.orientation) + frame_yaw};
    e.model.target = o.is_target;
    e.seen_fraction = o.seen_fraction;
    e.num_points = o.num_points;
    out.push_back(e);
  }
  *objects = std::move(out);
  return true;
}

}  // namespace

retrieval_msgs::DetectedObjectArray toDetectedObjectArray(const std::vector<retrieval_core::ObjectEstimate>& objects,
                                                          const std_msgs::Header& header,
                                                          const std::vector<retrieval_core::ObjectEstimate>& glimpses) {
  retrieval_msgs::DetectedObjectArray out;
  out.header = header;
  out.objects = toMsgs(objects);
  out.glimpses = toMsgs(glimpses);
  return out;
}

bool fromDetectedObjectArray(const retrieval_msgs::DetectedObjectArray& msg, const Eigen::Isometry3d& msg_in_cabinet,
                             std::vector<retrieval_core::ObjectEstimate>* objects, std::string* error,
                             std::vector<retrieval_core::ObjectEstimate>* glimpses) {
  std::vector<retrieval_core::ObjectEstimate> listed, glimpsed;
  if (!fromMsgs(msg.objects, msg_in_cabinet, &listed, error)) return false;
  if (glimpses != nullptr && !fromMsgs(msg.glimpses, msg_in_cabinet, &glimpsed, error)) return false;
  *objects = std::move(listed);
  if (glimpses != nullptr) *glimpses = std::move(glimpsed);
  return true;
}

}  // namespace retrieval_ros
