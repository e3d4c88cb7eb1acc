#include "sim_driver.h"

#include <geometry_msgs/TransformStamped.h>
#include <ros/package.h>
#include <sensor_msgs/JointState.h>

#include <malloc.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "arm_tf_publisher.h"

#include "retrieval_core/scene_file.h"
#include "retrieval_core/scene_generator.h"
#include "retrieval_core/scene_paths.h"
#include "retrieval_ros/cabinet_conversion.h"
#include "retrieval_ros/pose_conversion.h"
#include "ros_conversions.h"

namespace ur5e_bullet_sim {

using retrieval_core::JointVector;
using retrieval_core::Scene;

namespace {

const char* kOpticalFrame = "camera_depth_optical_frame";

// Throws SceneError for an unknown size or style, as a broken scene file does. An empty style is
// the paper's.
Scene generate(uint64_t seed, const std::string& size, const std::string& style_name) {
  retrieval_core::SceneStyle style = retrieval_core::SceneStyle::kPaper;
  if (!style_name.empty() && !retrieval_core::parseSceneStyle(style_name, &style))
    throw retrieval_core::SceneError("style: must be 'paper', 'easy' or 'authors' (got '" + style_name + "')");
  if (size == "small") return retrieval_core::generateScene(seed, retrieval_core::SceneSize::kSmall, style);
  if (size == "large") return retrieval_core::generateScene(seed, retrieval_core::SceneSize::kLarge, style);
  throw retrieval_core::SceneError("size: must be 'small' or 'large' (got '" + size + "')");
}

}  // namespace

SimDriver::SimDriver(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh), arm_(std::make_shared<UR5eArm>()) {
  std::string scene_file, size, style;
  int seed = 0;
  const std::string shipped = ros::package::getPath("ur5e_bullet_sim") + "/scenes";
  pnh_.param("scene_file", scene_file, shipped + "/default.yaml");
  // ~load_scene and ~generate_scene's save_path reach only these folders (default: the shipped
  // scenes and the folder of ~scene_file).
  pnh_.param("scene_roots", scene_roots_,
             std::vector<std::string>{shipped, std::filesystem::path(scene_file).parent_path().string()});
  pnh_.param("size", size, std::string());
  pnh_.param("seed", seed, 0);
  pnh_.param("style", style, std::string("paper"));
  pnh_.param("resolution_scale", resolution_scale_, 0.25);
  pnh_.param("joint_state_rate", joint_state_rate_, 100.0);
  pnh_.param("time_scale", time_scale_, 1.0);
  pnh_.param("start_tolerance", start_tolerance_, 0.01);
  pnh_.param("path_resolution", path_resolution_, 0.005);
  pnh_.param("camera_threads", camera_threads_, 2);
  pnh_.param("max_trajectory_points", max_trajectory_points_, 10000);
  int noise_seed = 0;
  pnh_.param("noise/depth_sigma", noise_.depth_sigma, 0.0);
  pnh_.param("noise/dropout", noise_.dropout, 0.0);
  pnh_.param("noise/label_error", noise_.label_error, 0.0);
  pnh_.param("noise/seed", noise_seed, 0);
  if (!(resolution_scale_ > 0.0 && resolution_scale_ <= 1.0))
    throw std::runtime_error("~resolution_scale must be in (0, 1] (got " + std::to_string(resolution_scale_) + ")");
  if (!(joint_state_rate_ >= 50.0 && joint_state_rate_ <= 1000.0))
    throw std::runtime_error("~joint_state_rate must be in [50, 1000] Hz (got " + std::to_string(joint_state_rate_) +
                             ")");
  if (!(time_scale_ > 0.0 && time_scale_ <= 100.0))
    throw std::runtime_error("~time_scale must be in (0, 100] (got " + std::to_string(time_scale_) + ")");
  if (!(start_tolerance_ > 0.0)) throw std::runtime_error("~start_tolerance must be > 0");
  if (!(path_resolution_ > 0.0 && path_resolution_ <= 0.05))
    throw std::runtime_error("~path_resolution must be in (0, 0.05] m");
  if (camera_threads_ < 1 || camera_threads_ > 16) throw std::runtime_error("~camera_threads must be in [1, 16]");
  if (max_trajectory_points_ < 2) throw std::runtime_error("~max_trajectory_points must be >= 2");
  if (seed < 0) throw std::runtime_error("~seed must be >= 0");
  if (scene_roots_.empty()) throw std::runtime_error("~scene_roots must name at least one folder");
  for (const auto& root : scene_roots_)
    if (!std::filesystem::is_directory(root)) throw std::runtime_error("~scene_roots: '" + root + "' is no folder");
  if (noise_seed < 0) throw std::runtime_error("~noise/seed must be >= 0");
  noise_.seed = static_cast<uint64_t>(noise_seed);
  if (const std::string error = validate(noise_); !error.empty()) throw std::runtime_error("~noise/" + error);
  intrinsics_ = retrieval_core::CameraIntrinsics::wristCamera(resolution_scale_);
  const auto& joints = retrieval_core::UR5eModel::jointNames();
  arm_tf_ = std::make_unique<ArmTfPublisher>(nh_, pnh_, robotDescription(),
                                             std::vector<std::string>(joints.begin(), joints.end()), static_tf_);

  joint_state_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", 10);
  cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>("camera/depth/points", 2);
  info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("camera/depth/camera_info", 2);
  label_pub_ = nh_.advertise<retrieval_msgs::LabelTable>("label_table", 1, true);
  cabinet_pub_ = nh_.advertise<retrieval_msgs::Cabinet>("cabinet", 1, true);

  Scene scene;
  try {
    scene = size.empty() ? retrieval_core::loadSceneFile(scene_file) : generate(static_cast<uint64_t>(seed), size, style);
  } catch (const retrieval_core::SceneError& e) {
    throw std::runtime_error(std::string("cannot load the first scene: ") + e.what());
  }
  std::string message;
  if (!setScene(scene, message)) throw std::runtime_error("cannot load the first scene: " + message);
  ROS_INFO_STREAM("sim: " << message);
}

SimDriver::~SimDriver() = default;

std::string SimDriver::robotDescription() {
  std::string xml;
  if (nh_.getParam("robot_description", xml)) return xml;
  // The repository's urdf/ (generated from the kinematic model the simulator moves).
  std::string file;
  pnh_.param("urdf_file", file, ros::package::getPath("ur5e_bullet_sim") + "/../../urdf/ur5e_gripper_camera.urdf");
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  if (!in || text.str().empty())
    throw std::runtime_error("robot_description is not set and ~urdf_file '" + file + "' cannot be read");
  nh_.setParam("robot_description", text.str());
  ROS_INFO_STREAM("sim: set " << nh_.resolveName("robot_description") << " from " << file);
  return text.str();
}

void SimDriver::start() {
  services_.push_back(pnh_.advertiseService("capture", &SimDriver::onCapture, this));
  services_.push_back(pnh_.advertiseService("grasp", &SimDriver::onGrasp, this));
  services_.push_back(pnh_.advertiseService("release", &SimDriver::onRelease, this));
  services_.push_back(pnh_.advertiseService("load_scene", &SimDriver::onLoadScene, this));
  services_.push_back(pnh_.advertiseService("generate_scene", &SimDriver::onGenerateScene, this));
  services_.push_back(pnh_.advertiseService("ground_truth", &SimDriver::onGroundTruth, this));
  services_.push_back(pnh_.advertiseService("cabinet", &SimDriver::onCabinet, this));
  const ros::WallDuration period(1.0 / joint_state_rate_);
  joint_state_timer_ = nh_.createWallTimer(period, &SimDriver::onJointStateTimer, this);
  control_timer_ = nh_.createWallTimer(period, &SimDriver::onControlTimer, this);
  action_server_ = std::make_unique<ActionServer>(
      nh_, "arm/follow_joint_trajectory", [this](GoalHandle g) { onGoal(g); }, [this](GoalHandle g) { onCancel(g); },
      false);
  action_server_->start();
}

bool SimDriver::setScene(const Scene& scene, std::string& message) {
  std::unique_ptr<SimWorld> world;
  try {
    world = std::make_unique<SimWorld>(scene, arm_);
    world->setCameraNoise(noise_);  // the noise source restarts from ~noise/seed with each scene
  } catch (const std::exception& e) {  // SceneError from validation
    message = e.what();
    return false;
  }
  const PathCheckReport home = world->checkConfiguration(world->joints());
  {
    std::lock_guard<std::mutex> lock(world_mutex_);
    if (executing_) {
      message = "the arm is executing a trajectory; scene not changed";
      return false;
    }
    world_ = std::move(world);  // the previous scene's world is freed here
    setJoints(world_->joints());
  }
  // glibc keeps what was freed in its arenas: without this the node's resident memory stays at the
  // high-water mark of the scenes and paths so far (a 30-goal soak: 40 MB at goal 10, 51 MB from goal
  // 22 on, flat), which hides whether anything grows. Give it back.
  malloc_trim(0);
  if (!home.ok)
    ROS_WARN_STREAM("sim: the home configuration is in collision in scene '" << scene.name << "': " << home.message);
  publishSceneTopics();
  message = "loaded scene '" + scene.name + "' (" + std::to_string(scene.objects.size()) + " objects); arm at home";
  return true;
}

void SimDriver::publishSceneTopics() {
  Scene scene;
  {
    std::lock_guard<std::mutex> lock(world_mutex_);
    scene = world_->scene();
  }
  const ros::Time stamp = nextStamp();
  std_msgs::Header header;
  header.stamp = stamp;
  header.frame_id = "cabinet";
  label_pub_.publish(toLabelTable(scene, header));
  const retrieval_msgs::Cabinet cabinet = retrieval_ros::toCabinetMsg(scene.cabinet, stamp);
  {
    std::lock_guard<std::mutex> lock(cabinet_mutex_);
    cabinet_msg_ = cabinet;
  }
  cabinet_pub_.publish(cabinet);
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = "world";
  t.child_frame_id = "cabinet";
  t.transform.translation.x = scene.cabinet.x;
  t.transform.translation.y = scene.cabinet.y;
  t.transform.translation.z = scene.cabinet.z;
  t.transform.rotation = retrieval_ros::yawToQuaternion(scene.cabinet.yaw);
  static_tf_.sendTransform(t);
}

ros::Time SimDriver::nextStamp() {
  std::lock_guard<std::mutex> lock(stamp_mutex_);
  ros::Time now = ros::Time::now();
  if (now <= last_stamp_) now = last_stamp_ + ros::Duration(0, 1000);
  last_stamp_ = now;
  return now;
}

void SimDriver::setJoints(const JointVector& q) {
  world_->setJoints(q);
  std::lock_guard<std::mutex> lock(joints_mutex_);
  published_q_ = q;
}

void SimDriver::publishJointState(const JointVector& q, const ros::Time& stamp) {
  sensor_msgs::JointState msg;
  msg.header.stamp = stamp;
  const auto& names = retrieval_core::UR5eModel::jointNames();
  msg.name.assign(names.begin(), names.end());
  msg.position.assign(q.data(), q.data() + q.size());
  arm_tf_->publish(msg.name, msg.position, stamp);  // tf first: a cloud's transform is there before it is
  joint_state_pub_.publish(msg);
}

void SimDriver::onJointStateTimer(const ros::WallTimerEvent&) {
  JointVector q;
  {
    std::lock_guard<std::mutex> lock(joints_mutex_);
    q = published_q_;
  }
  publishJointState(q, nextStamp());
}

void SimDriver::onGoal(GoalHandle goal) {
  const auto& trajectory = goal.getGoal()->trajectory;
  std::vector<TrajectoryPointIn> points;
  for (const auto& p : trajectory.points) {
    TrajectoryPointIn in;
    in.time = p.time_from_start.toSec();
    in.positions = p.positions;
    in.velocities = p.velocities;
    points.push_back(in);
  }
  retrieval_msgs::FollowJointTrajectoryResult result;
  std::lock_guard<std::mutex> lock(world_mutex_);
  TrajectoryCheck check =
      checkTrajectory(trajectory.joint_names, points, world_->joints(), arm_->model().limits(), start_tolerance_,
                      static_cast<size_t>(max_trajectory_points_));
  if (check.ok()) {
    const PathCheckReport collision = world_->checkPath(check.path.points, path_resolution_);
    if (!collision.ok) {
      check.error_code = kInvalidGoal;
      check.message = "collision along the path: " + collision.message;
    }
  }
  if (!check.ok()) {
    result.error_code = check.error_code;
    result.error_string = check.message;
    ROS_WARN_STREAM("sim: trajectory rejected: " << check.message);
    goal.setRejected(result, check.message);
    return;
  }
  if (executing_) {
    result.error_code = retrieval_msgs::FollowJointTrajectoryResult::SUCCESSFUL;
    result.error_string = "replaced by a newer goal";
    active_goal_.setCanceled(result, result.error_string);
  }
  goal.setAccepted();
  active_goal_ = goal;
  active_path_ = check.path;
  active_start_ = ros::WallTime::now();
  executing_ = true;
}

void SimDriver::onCancel(GoalHandle goal) {
  std::lock_guard<std::mutex> lock(world_mutex_);
  if (!executing_ || goal != active_goal_) return;
  executing_ = false;
  retrieval_msgs::FollowJointTrajectoryResult result;
  result.error_string = "canceled; the arm stopped where it was";
  goal.setCanceled(result, result.error_string);
}

void SimDriver::onControlTimer(const ros::WallTimerEvent&) {
  std::lock_guard<std::mutex> lock(world_mutex_);
  if (!executing_) return;
  const double t = (ros::WallTime::now() - active_start_).toSec() * time_scale_;
  const JointVector q = interpolate(active_path_, t);
  setJoints(q);
  retrieval_msgs::FollowJointTrajectoryFeedback feedback;
  feedback.header.stamp = ros::Time::now();
  const auto& names = retrieval_core::UR5eModel::jointNames();
  feedback.joint_names.assign(names.begin(), names.end());
  feedback.desired.positions.assign(q.data(), q.data() + q.size());
  feedback.actual.positions = feedback.desired.positions;
  feedback.error.positions.assign(q.size(), 0.0);
  feedback.desired.time_from_start = ros::Duration(std::min(t, active_path_.duration()));
  active_goal_.publishFeedback(feedback);
  if (t < active_path_.duration()) return;
  executing_ = false;
  retrieval_msgs::FollowJointTrajectoryResult result;
  result.error_code = retrieval_msgs::FollowJointTrajectoryResult::SUCCESSFUL;
  active_goal_.setSucceeded(result);
}

bool SimDriver::onCapture(retrieval_msgs::Capture::Request&, retrieval_msgs::Capture::Response& res) {
  arm_tf_->awaitStartup();
  retrieval_core::LabelledCloud cloud;
  JointVector q;
  ros::Time stamp;
  {
    std::lock_guard<std::mutex> lock(world_mutex_);
    cloud = world_->capture(intrinsics_, camera_threads_);
    q = world_->joints();
    stamp = nextStamp();
  }
  // A joint state with the cloud's own stamp: tf at that stamp is exactly the pose it was taken from.
  publishJointState(q, stamp);
  std_msgs::Header header;
  header.stamp = stamp;
  header.frame_id = kOpticalFrame;
  res.cloud = toPointCloud2(cloud, header);
  res.camera_info = toCameraInfo(intrinsics_, header);
  cloud_pub_.publish(res.cloud);
  info_pub_.publish(res.camera_info);
  res.success = true;
  res.message = std::to_string(cloud.points.size()) + " points";
  return true;
}

bool SimDriver::onGrasp(retrieval_msgs::Grasp::Request& req, retrieval_msgs::Grasp::Response& res) {
  std::lock_guard<std::mutex> lock(world_mutex_);
  if (executing_) {
    res.message = "the arm is executing a trajectory";
    return true;
  }
  const GraspResult r = world_->grasp(req.label);
  res.success = r.ok;
  res.message = r.message;
  return true;
}

bool SimDriver::onRelease(retrieval_msgs::Release::Request&, retrieval_msgs::Release::Response& res) {
  std::lock_guard<std::mutex> lock(world_mutex_);
  if (executing_) {
    res.message = "the arm is executing a trajectory";
    return true;
  }
  const ReleaseResult r = world_->release();
  res.success = r.ok;
  res.message = r.message;
  res.placed_name = r.name;
  res.placed_pose.x = r.pose.x;
  res.placed_pose.y = r.pose.y;
  res.placed_pose.theta = r.pose.yaw;
  return true;
}

bool SimDriver::onLoadScene(retrieval_msgs::LoadScene::Request& req, retrieval_msgs::LoadScene::Response& res) {
  try {
    const Scene scene = retrieval_core::loadSceneFile(retrieval_core::resolveScenePath(req.path, scene_roots_));
    res.success = setScene(scene, res.message);
    if (res.success) res.scene_name = scene.name;
  } catch (const retrieval_core::SceneError& e) {
    res.success = false;
    res.message = std::string(e.what()) + " (previous scene kept)";
  }
  if (!res.success) ROS_WARN_STREAM("sim: load_scene: " << res.message);
  return true;
}

bool SimDriver::onGenerateScene(retrieval_msgs::GenerateScene::Request& req,
                                retrieval_msgs::GenerateScene::Response& res) {
  try {
    const Scene scene = generate(req.seed, req.size, req.style);
    if (!req.save_path.empty())
      retrieval_core::saveSceneFile(scene, retrieval_core::resolveSceneSavePath(req.save_path, scene_roots_));
    res.success = setScene(scene, res.message);
    if (res.success) res.scene_name = scene.name;
  } catch (const retrieval_core::SceneError& e) {
    res.success = false;
    res.message = std::string(e.what()) + " (previous scene kept)";
  }
  return true;
}

bool SimDriver::onCabinet(retrieval_msgs::GetCabinet::Request&, retrieval_msgs::GetCabinet::Response& res) {
  std::lock_guard<std::mutex> lock(cabinet_mutex_);
  res.cabinet = cabinet_msg_;
  return true;
}

// EVALUATION ONLY: the true scene. The planner never calls this.
bool SimDriver::onGroundTruth(retrieval_msgs::GroundTruth::Request&, retrieval_msgs::GroundTruth::Response& res) {
  std::lock_guard<std::mutex> lock(world_mutex_);
  res.scene_yaml = retrieval_core::sceneToYaml(world_->scene());
  return true;
}

}  // namespace ur5e_bullet_sim
