#include "viz_server.h"

#include <tf2_eigen/tf2_eigen.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "retrieval_core/camera_model.h"
#include "retrieval_ros/cabinet_conversion.h"
#include "retrieval_ros/marker_conversion.h"
#include "retrieval_ros/octomap_conversion.h"
#include "retrieval_ros/params.h"
#include "retrieval_viz/output_path.h"

namespace retrieval_viz {

using retrieval_ros::MarkerAction;
using retrieval_ros::MarkerData;

namespace {

std::string joined(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : sep) + p;
  return out;
}

}  // namespace

VizServer::VizServer(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh), tf_listener_(tf_buffer_) {
  readParameters();
  std::string error;
  if (!loadRobot(&error)) ROS_WARN("retrieval_viz: %s; the robot is left out until it loads", error.c_str());

  subscribers_.push_back(nh_.subscribe("cabinet", 1, &VizServer::cabinetCallback, this));
  for (const std::string& topic : marker_topics_)
    subscribers_.push_back(nh_.subscribe<visualization_msgs::MarkerArray>(
        topic, 5, [this, topic](const visualization_msgs::MarkerArray::ConstPtr& m) { markerCallback(topic, m); }));
  if (draw_map_) {
    subscribers_.push_back(nh_.subscribe("octomap_binary", 1, &VizServer::octomapCallback, this));
    subscribers_.push_back(nh_.subscribe("detected_objects", 1, &VizServer::objectsCallback, this));
  }
  if (auto_snapshot_) {
    subscribers_.push_back(nh_.subscribe(action_ns_ + "/goal", 5, &VizServer::goalCallback, this));
    subscribers_.push_back(nh_.subscribe(action_ns_ + "/feedback", 50, &VizServer::feedbackCallback, this));
    subscribers_.push_back(nh_.subscribe(action_ns_ + "/result", 5, &VizServer::resultCallback, this));
    strip_timer_ = nh_.createTimer(ros::Duration(0.05), &VizServer::stripTimer, this);
  }
  snapshot_srv_ = pnh_.advertiseService("snapshot", &VizServer::snapshotService, this);
  ROS_INFO("retrieval_viz: %dx%d %s view into %s; markers from %s%s%s", view_options_.width, view_options_.height,
           viewPresetNames()[static_cast<int>(default_view_)].c_str(), output_dir_.c_str(),
           joined(marker_topics_, ", ").c_str(), draw_map_ ? ", the map from /octomap_binary" : "",
           auto_snapshot_ ? ("; a stage strip per " + action_ns_ + " goal").c_str() : "");
}

void VizServer::readParameters() {
  using retrieval_ros::nonEmptyParam;
  using retrieval_ros::paramInRange;
  output_dir_ = nonEmptyParam(pnh_, "output_dir", "/tmp/retrieval_viz");
  view_options_.width = paramInRange(pnh_, "width", 1280, 16, 8192);
  view_options_.height = paramInRange(pnh_, "height", 720, 16, 8192);
  view_options_.fov_y_deg = paramInRange(pnh_, "fov_deg", view_options_.fov_y_deg, 10.0, 120.0);
  view_options_.front_azimuth_deg =
      paramInRange(pnh_, "front_azimuth_deg", view_options_.front_azimuth_deg, -180.0, 180.0);
  view_options_.front_elevation_deg =
      paramInRange(pnh_, "front_elevation_deg", view_options_.front_elevation_deg, -60.0, 85.0);
  const std::string view = nonEmptyParam(pnh_, "view", "front");
  if (!parseViewPreset(view, &default_view_))
    throw std::invalid_argument("~view must be one of " + joined(viewPresetNames(), ", ") + " (got '" + view + "')");
  render_options_.supersample = paramInRange(pnh_, "supersample", 1, 1, 4);
  std::vector<double> bg{1.0, 1.0, 1.0};
  pnh_.param("background", bg, bg);
  if (bg.size() != 3) throw std::invalid_argument("~background must be [r, g, b] in [0, 1]");
  render_options_.background = {static_cast<float>(bg[0]), static_cast<float>(bg[1]), static_cast<float>(bg[2]), 1.0f};
  if (const std::string bad = render_options_.validate(); !bad.empty()) throw std::invalid_argument("~" + bad);
  pnh_.param("font", render_options_.font, std::string("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"));
  if (!render_options_.font.empty() && !std::filesystem::exists(render_options_.font)) {
    ROS_WARN("retrieval_viz: ~font '%s' does not exist: pictures without labels", render_options_.font.c_str());
    render_options_.font.clear();
  }
  const std::string geometry = nonEmptyParam(pnh_, "geometry", "visual");
  if (geometry != "visual" && geometry != "collision")
    throw std::invalid_argument("~geometry must be 'visual' or 'collision' (got '" + geometry + "')");
  collision_geometry_ = geometry == "collision";
  robot_param_ = nonEmptyParam(pnh_, "robot_description", "robot_description");
  world_frame_ = nonEmptyParam(pnh_, "world_frame", "world");
  camera_frame_ = nonEmptyParam(pnh_, "camera_frame", "camera_depth_optical_frame");
  marker_topics_ = {"/retrieval/markers"};
  pnh_.param("marker_topics", marker_topics_, marker_topics_);
  pnh_.param("draw_map", draw_map_, draw_map_);
  unobserved_stride_ = paramInRange(pnh_, "map_unobserved_stride", unobserved_stride_, 1, 16);
  pnh_.param("auto_snapshot", auto_snapshot_, auto_snapshot_);
  snapshot_delay_ = paramInRange(pnh_, "snapshot_delay", snapshot_delay_, 0.0, 10.0);
  action_ns_ = nonEmptyParam(pnh_, "action_ns", "/retrieve_object");
  montage_columns_ = paramInRange(pnh_, "montage_columns", montage_columns_, 1, 16);
  montage_tile_width_ = paramInRange(pnh_, "montage_tile_width", montage_tile_width_, 64, 2048);
  if (const std::string bad = view_options_.validate(); !bad.empty()) throw std::invalid_argument("~" + bad);
  std::string probe, error;
  if (!resolveOutputPath(output_dir_, "probe.png", &probe, &error))
    throw std::invalid_argument("~output_dir: " + error);
}

bool VizServer::loadRobot(std::string* error) {
  std::string xml;
  if (!nh_.getParam(robot_param_, xml)) {
    *error = "no URDF on the parameter " + robot_param_;
    return false;
  }
  auto model = std::make_unique<RobotModel>();
  if (!RobotModel::fromUrdf(xml, collision_geometry_, model.get(), error)) return false;
  if (model->skippedMeshes() > 0)
    ROS_WARN("retrieval_viz: %zu mesh elements of the URDF are not drawn (boxes, cylinders and spheres are)",
             model->skippedMeshes());
  robot_ = std::move(model);
  return true;
}

void VizServer::cabinetCallback(const retrieval_msgs::Cabinet::ConstPtr& msg) {
  if (const std::string bad = retrieval_ros::checkCabinetMsg(*msg); !bad.empty()) {
    ROS_ERROR("retrieval_viz: /cabinet refused: %s", bad.c_str());
    return;
  }
  cabinet_ = msg;
}

void VizServer::markerCallback(const std::string& topic, const visualization_msgs::MarkerArray::ConstPtr& msg) {
  for (const auto& m : msg->markers) {
    MarkerAction action;
    MarkerData data;
    std::string why;
    if (!retrieval_ros::fromMarkerMsg(m, &action, &data, &why)) {
      ++refused_markers_;
      ROS_WARN_THROTTLE(5.0, "retrieval_viz: marker %s/%d on %s skipped (%lu so far): %s", m.ns.c_str(), m.id,
                        topic.c_str(), static_cast<unsigned long>(refused_markers_), why.c_str());
      continue;
    }
    if (action == MarkerAction::kDeleteAll)
      markers_.clear(topic);
    else if (action == MarkerAction::kDelete)
      markers_.remove(topic, data.ns, data.id);
    else
      markers_.add(topic, m.header.frame_id, data);
  }
}

void VizServer::octomapCallback(const retrieval_msgs::Octomap::ConstPtr& msg) { octomap_ = msg; }
void VizServer::objectsCallback(const retrieval_msgs::DetectedObjectArray::ConstPtr& msg) { objects_ = msg; }

bool VizServer::lookup(const std::string& frame, Eigen::Isometry3d* frame_in_world) {
  try {
    *frame_in_world = tf2::transformToEigen(tf_buffer_.lookupTransform(world_frame_, frame, ros::Time(0)));
    return true;
  } catch (const tf2::TransformException&) {
  }
  if (cabinet_ && frame == retrieval_ros::cabinetFrame(*cabinet_)) {  // before tf has the cabinet
    *frame_in_world = retrieval_ros::fromCabinetMsg(*cabinet_).pose();
    return true;
  }
  return frame == world_frame_ ? (*frame_in_world = Eigen::Isometry3d::Identity(), true) : false;
}

void VizServer::buildScene(RenderScene* scene, std::vector<std::string>* notes) {
  std::string error;
  if (!robot_ && !loadRobot(&error)) notes->push_back("no robot (" + error + ")");
  if (robot_) {
    std::map<std::string, Eigen::Isometry3d> poses;
    std::vector<std::string> missing;
    for (const std::string& link : robot_->drawnLinks()) {
      Eigen::Isometry3d pose;
      if (lookup(link, &pose)) poses[link] = pose;
    }
    addRobot(*robot_, poses, scene, &missing);
    if (!missing.empty()) notes->push_back("no tf to " + world_frame_ + " for the links " + joined(missing, ", "));
  }
  if (!cabinet_) {
    notes->push_back("no /cabinet yet");
  } else {
    const retrieval_core::Cabinet cabinet = retrieval_ros::fromCabinetMsg(*cabinet_);
    addCabinet(cabinet, scene);
    if (draw_map_ && octomap_) {
      retrieval_ros::MapFrames frames;
      frames.cabinet = cabinet;
      frames.cabinet_frame = retrieval_ros::cabinetFrame(*cabinet_);
      frames.world_frame = world_frame_;
      retrieval_core::WorldModel map;
      const bool paired = objects_ && objects_->header.stamp == octomap_->header.stamp;
      const bool ok =
          paired
              ? retrieval_ros::worldModelFromMapMsgs(*octomap_, *objects_, frames, octomap_->resolution, &map, &error)
              : retrieval_ros::worldModelFromOctomapMsg(*octomap_, frames, octomap_->resolution, &map, &error);
      if (!ok) {
        notes->push_back("map left out: " + error);
      } else {
        for (const MarkerData& m : mapMarkers(map, unobserved_stride_)) addMarker(m, cabinet.pose(), scene);
      }
    }
  }
  size_t skipped = 0;
  std::string first;
  for (const StoredMarker* s : markers_.all()) {
    Eigen::Isometry3d frame_in_world;
    std::string why;
    if (!lookup(s->frame, &frame_in_world))
      why = "no tf from '" + s->frame + "' to " + world_frame_;
    else
      why = addMarker(s->marker, frame_in_world, scene);
    if (!why.empty()) {
      if (skipped++ == 0) first = s->marker.ns + "/" + std::to_string(s->marker.id) + ": " + why;
      ROS_WARN_THROTTLE(5.0, "retrieval_viz: marker %s/%d skipped: %s", s->marker.ns.c_str(), s->marker.id,
                        why.c_str());
    }
  }
  if (skipped > 0) notes->push_back(std::to_string(skipped) + " markers skipped (first " + first + ")");
}

bool VizServer::render(ViewPreset view, Image* picture, std::string* error, std::string* notes) {
  std::vector<std::string> left_out;
  RenderScene scene;
  buildScene(&scene, &left_out);
  ViewCamera camera;
  if (view == ViewPreset::kCamera) {
    Eigen::Isometry3d optical;
    if (!lookup(camera_frame_, &optical)) {
      *error = "no tf from '" + camera_frame_ + "' to " + world_frame_ + " for the camera view";
      return false;
    }
    camera = cameraView(optical, retrieval_core::CameraIntrinsics::wristCamera(1.0), view_options_);
  } else {
    if (!cabinet_) {
      *error = "no /cabinet yet: the " + viewPresetNames()[static_cast<int>(view)] + " view frames the cabinet";
      return false;
    }
    const retrieval_core::Cabinet cabinet = retrieval_ros::fromCabinetMsg(*cabinet_);
    camera = view == ViewPreset::kTop ? topView(cabinet, view_options_) : frontView(cabinet, view_options_);
  }
  *notes = joined(left_out, "; ");
  return renderer_.render(scene, camera, render_options_, picture, error);
}

bool VizServer::snapshotService(retrieval_msgs::Snapshot::Request& req, retrieval_msgs::Snapshot::Response& res) {
  res.success = false;
  ViewPreset view = default_view_;
  if (!req.view.empty() && !parseViewPreset(req.view, &view)) {
    res.message = "unknown view '" + req.view + "' (one of " + joined(viewPresetNames(), ", ") + ")";
    return true;
  }
  std::string path;
  if (!resolveOutputPath(output_dir_, req.path, &path, &res.message)) return true;
  const auto start = std::chrono::steady_clock::now();
  Image picture;
  std::string notes;
  if (!render(view, &picture, &res.message, &notes)) return true;
  res.render_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!writePng(picture, path, &res.message)) return true;
  res.success = true;
  res.path = path;
  res.message = notes.empty() ? "written" : "written; " + notes;
  ROS_INFO("retrieval_viz: %s (%.3f s)%s%s", path.c_str(), res.render_time, notes.empty() ? "" : ": ", notes.c_str());
  return true;
}

void VizServer::startStrip(const std::string& goal_id) {
  goal_id_ = goal_id;
  char name[32];
  std::snprintf(name, sizeof(name), "goal_%03d", ++strips_);
  strip_dir_ = name;
  policy_.reset();
  pending_.clear();
  tiles_.clear();
  ROS_INFO("retrieval_viz: the stage strip of goal %s goes to %s/%s", goal_id.c_str(), output_dir_.c_str(), name);
}

void VizServer::queuePicture(const std::string& name) {
  if (!name.empty()) pending_.emplace_back(ros::WallTime::now() + ros::WallDuration(snapshot_delay_), name);
}

void VizServer::goalCallback(const retrieval_msgs::RetrieveObjectActionGoal::ConstPtr& msg) {
  startStrip(msg->goal_id.id);
}

void VizServer::feedbackCallback(const retrieval_msgs::RetrieveObjectActionFeedback::ConstPtr& msg) {
  if (msg->status.goal_id.id != goal_id_) startStrip(msg->status.goal_id.id);  // started before this node
  queuePicture(policy_.onFeedback(msg->feedback.stage));
}

void VizServer::resultCallback(const retrieval_msgs::RetrieveObjectActionResult::ConstPtr& msg) {
  if (msg->status.goal_id.id != goal_id_) return;
  queuePicture(policy_.onResult(msg->result.success));
}

void VizServer::stripTimer(const ros::TimerEvent&) {
  while (!pending_.empty() && pending_.front().first <= ros::WallTime::now()) {
    const std::string name = pending_.front().second;
    pending_.pop_front();
    char file[96];
    std::snprintf(file, sizeof(file), "%s/%02zu_%s.png", strip_dir_.c_str(), tiles_.size() + 1, name.c_str());
    std::string path, error, notes;
    Image picture;
    if (!resolveOutputPath(output_dir_, file, &path, &error) || !render(default_view_, &picture, &error, &notes) ||
        !writePng(picture, path, &error)) {
      ROS_ERROR("retrieval_viz: strip picture %s not written: %s", file, error.c_str());
      continue;
    }
    const int tile_height = std::max(1, picture.height * montage_tile_width_ / picture.width);
    tiles_.emplace_back(name, resized(picture, montage_tile_width_, tile_height));
    if (!caption_font_ && !render_options_.font.empty())
      caption_font_ = std::make_unique<TextRenderer>(render_options_.font);
    std::string montage_path;
    const Image sheet = montage(tiles_, montage_columns_, montage_tile_width_,
                                caption_font_ && caption_font_->ok() ? caption_font_.get() : nullptr);
    if (!resolveOutputPath(output_dir_, strip_dir_ + "/montage.png", &montage_path, &error) ||
        !writePng(sheet, montage_path, &error))
      ROS_ERROR("retrieval_viz: montage not written: %s", error.c_str());
    ROS_INFO("retrieval_viz: strip %s%s%s", path.c_str(), notes.empty() ? "" : ": ", notes.c_str());
  }
}

}  // namespace retrieval_viz
