#include "retrieval_markers.h"

namespace retrieval_planner {

namespace {

geometry_msgs::Point toPoint(const Eigen::Vector3d& p) {
  geometry_msgs::Point m;
  m.x = p.x();
  m.y = p.y();
  m.z = p.z();
  return m;
}

std_msgs::ColorRGBA colour(float r, float g, float b, float a) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

}  // namespace

visualization_msgs::MarkerArray buildRetrievalMarkers(const PipelineResult& result, const std::string& frame,
                                                      const ros::Time& stamp) {
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);
  auto base = [&](const std::string& ns, int id, int type) {
    visualization_msgs::Marker m;
    m.header.frame_id = frame;
    m.header.stamp = stamp;
    m.ns = ns;
    m.id = id;
    m.type = type;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    return m;
  };
  const auto& grid = result.map.grid();
  auto cells = [&](const std::string& ns, int id, const VoxelSet& set, const std_msgs::ColorRGBA& c) {
    if (set.empty()) return;
    visualization_msgs::Marker m = base(ns, id, visualization_msgs::Marker::CUBE_LIST);
    m.scale.x = m.scale.y = m.scale.z = grid.resolution;
    m.color = c;
    for (uint32_t cell : set.cells()) m.points.push_back(toPoint(grid.centre(cell)));
    array.markers.push_back(m);
  };
  const ReachabilityResult& reach = result.reachability;
  if (reach.ok) {
    cells("v_target", 0, reach.target.swept, colour(0.1f, 0.8f, 0.2f, 0.25f));
    for (size_t i = 0; i < reach.picks.size(); ++i)
      if (reach.picks[i]) cells("pick_volumes", static_cast<int>(i), reach.picks[i]->swept, colour(0.9f, 0.6f, 0.1f, 0.2f));
  }
  for (size_t i = 0; i < result.plan.steps.size(); ++i) {
    const PlanStep& s = result.plan.steps[i];
    const double z = 0.03;
    visualization_msgs::Marker arrow = base("moves", static_cast<int>(i), visualization_msgs::Marker::ARROW);
    arrow.scale.x = 0.008;
    arrow.scale.y = 0.016;
    arrow.scale.z = 0.02;
    arrow.color = colour(0.2f, 0.4f, 1.0f, 0.9f);
    arrow.points.push_back(toPoint({s.pick.x, s.pick.y, z}));
    arrow.points.push_back(toPoint({s.place.x, s.place.y, z}));
    array.markers.push_back(arrow);
    visualization_msgs::Marker text = base("move_labels", static_cast<int>(i), visualization_msgs::Marker::TEXT_VIEW_FACING);
    text.pose.position = toPoint({s.place.x, s.place.y, z + 0.04});
    text.scale.z = 0.025;
    text.color = colour(1.0f, 1.0f, 1.0f, 1.0f);
    const bool known = s.object >= 0 && s.object < static_cast<int>(result.map.objects.size());
    text.text = std::to_string(i + 1) + ": " + (known ? result.map.objects[s.object].model.name : "label " + std::to_string(s.label));
    array.markers.push_back(text);
  }
  for (size_t i = 0; i < result.views.size(); ++i) {
    const TakenView& v = result.views[i];
    visualization_msgs::Marker arrow = base("viewpoints", static_cast<int>(i), visualization_msgs::Marker::ARROW);
    arrow.scale.x = 0.006;
    arrow.scale.y = 0.012;
    arrow.scale.z = 0.015;
    arrow.color = v.stage == Stage::kSas   ? colour(1.0f, 0.5f, 0.0f, 0.9f)
                  : v.stage == Stage::kFas ? colour(0.8f, 0.1f, 0.8f, 0.9f)
                                           : colour(0.0f, 0.8f, 0.8f, 0.9f);
    const Eigen::Vector3d o = v.view.camera_in_cabinet.translation();
    arrow.points.push_back(toPoint(o));
    arrow.points.push_back(toPoint(o + 0.1 * v.view.camera_in_cabinet.linear().col(2)));
    array.markers.push_back(arrow);
  }
  return array;
}

}  // namespace retrieval_planner
