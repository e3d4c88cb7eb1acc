#include "arm_tf_publisher.h"

#include <geometry_msgs/TransformStamped.h>

#include <stdexcept>

namespace ur5e_bullet_sim {

namespace {

ArmTfPublisher::Mode readMode(ros::NodeHandle& pnh) {
  XmlRpc::XmlRpcValue value;
  if (!pnh.getParam("publish_tf", value)) return ArmTfPublisher::Mode::kAuto;
  if (value.getType() == XmlRpc::XmlRpcValue::TypeBoolean)
    return static_cast<bool>(value) ? ArmTfPublisher::Mode::kOn : ArmTfPublisher::Mode::kOff;
  if (value.getType() == XmlRpc::XmlRpcValue::TypeString) {
    const std::string s = static_cast<std::string>(value);
    if (s == "auto") return ArmTfPublisher::Mode::kAuto;
    if (s == "true") return ArmTfPublisher::Mode::kOn;
    if (s == "false") return ArmTfPublisher::Mode::kOff;
  }
  throw std::runtime_error("~publish_tf must be true, false or \"auto\"");
}

geometry_msgs::TransformStamped toMsg(const LinkTransform& t, const ros::Time& stamp) {
  geometry_msgs::TransformStamped m;
  m.header.stamp = stamp;
  m.header.frame_id = t.parent;
  m.child_frame_id = t.child;
  m.transform.translation.x = t.transform.translation().x();
  m.transform.translation.y = t.transform.translation().y();
  m.transform.translation.z = t.transform.translation().z();
  const Eigen::Quaterniond q(t.transform.linear());
  m.transform.rotation.x = q.x();
  m.transform.rotation.y = q.y();
  m.transform.rotation.z = q.z();
  m.transform.rotation.w = q.w();
  return m;
}

}  // namespace

ArmTfPublisher::ArmTfPublisher(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& urdf_xml,
                               const std::vector<std::string>& driven, tf2_ros::StaticTransformBroadcaster& static_tf)
    : mode_(readMode(pnh)), static_tf_(static_tf), started_(ros::WallTime::now()) {
  if (mode_ == Mode::kOff) {
    // A private parameter outlives the node in the master: say so, or a later start looks broken.
    ROS_WARN(
        "sim: ~publish_tf is false: the driver does not publish the arm's tf (another node must, or fusion "
        "cannot place the clouds; rosparam delete %s for the default)",
        pnh.resolveName("publish_tf").c_str());
    return;
  }
  try {
    tree_ = std::make_unique<RobotTfTree>(urdf_xml);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("/robot_description: ") + e.what() + " (~publish_tf needs it)");
  }
  std::vector<LinkTransform> probe;
  std::string error;
  if (!tree_->movingTransforms(driven, std::vector<double>(driven.size(), 0.0), &probe, &error))
    throw std::runtime_error("/robot_description moves a joint the driver does not report (" + error +
                             "): set ~publish_tf false and publish that robot's tf otherwise");
  if (mode_ == Mode::kAuto) tf_sub_ = nh.subscribe("tf", 100, &ArmTfPublisher::onTf, this);
}

void ArmTfPublisher::onTf(const ros::MessageEvent<tf2_msgs::TFMessage const>& event) {
  const std::string& publisher = event.getPublisherName();
  if (publisher == ros::this_node::getName()) return;
  for (const auto& t : event.getMessage()->transforms) {
    const std::string& child =
        !t.child_frame_id.empty() && t.child_frame_id[0] == '/' ? t.child_frame_id.substr(1) : t.child_frame_id;
    if (!tree_->movingChild(child)) continue;
    std::lock_guard<std::mutex> lock(mutex_);
    last_foreign_ = ros::WallTime::now();
    foreign_ = publisher;
    return;
  }
}

void ArmTfPublisher::awaitStartup() const {
  if (mode_ != Mode::kAuto) return;
  const double left = kYieldTime - (ros::WallTime::now() - started_).toSec();
  if (left > 0.0) ros::WallDuration(left + 0.02).sleep();
}

bool ArmTfPublisher::active() {
  bool now_active = mode_ == Mode::kOn;
  if (mode_ == Mode::kAuto) {
    const ros::WallTime now = ros::WallTime::now();
    now_active =
        (now - started_).toSec() >= kYieldTime && (foreign_.empty() || (now - last_foreign_).toSec() >= kYieldTime);
    if (now_active && !publishing_)
      ROS_INFO("sim: publishing the arm's tf (no other node publishes it; ~publish_tf auto)");
    else if (!now_active && publishing_)
      ROS_INFO("sim: %s publishes the arm's tf: the driver stops publishing its own (~publish_tf auto)",
               foreign_.c_str());
  }
  publishing_ = now_active;
  return now_active;
}

void ArmTfPublisher::publish(const std::vector<std::string>& names, const std::vector<double>& positions,
                             const ros::Time& stamp) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!tree_ || !active()) return;
  if (!fixed_sent_) {
    std::vector<geometry_msgs::TransformStamped> fixed;
    for (const LinkTransform& t : tree_->fixedTransforms()) fixed.push_back(toMsg(t, stamp));
    static_tf_.sendTransform(fixed);
    fixed_sent_ = true;
  }
  std::vector<LinkTransform> moving;
  std::string error;
  if (!tree_->movingTransforms(names, positions, &moving, &error)) {
    ROS_ERROR_THROTTLE(5.0, "sim: no tf for this joint state: %s", error.c_str());
    return;
  }
  std::vector<geometry_msgs::TransformStamped> msgs;
  for (const LinkTransform& t : moving) msgs.push_back(toMsg(t, stamp));
  tf_.sendTransform(msgs);
}

}  // namespace ur5e_bullet_sim
