#include "retrieval_viz/robot_model.h"

#include <urdf_parser/urdf_parser.h>

#include <functional>
#include <set>

namespace retrieval_viz {

namespace {

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return t;
}

}  // namespace

bool RobotModel::fromUrdf(const std::string& xml, bool collision, RobotModel* model, std::string* error) {
  urdf::ModelInterfaceSharedPtr urdf;
  try {
    urdf = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    *error = std::string("URDF does not parse: ") + e.what();
    return false;
  }
  if (!urdf || !urdf->getRoot()) {
    *error = "URDF does not parse (see urdfdom's message above)";
    return false;
  }
  RobotModel out;
  out.root_ = urdf->getRoot()->name;
  auto add = [&](const std::string& link, const urdf::GeometrySharedPtr& g, const urdf::Pose& origin,
                 const urdf::MaterialSharedPtr& material) {
    if (!g) return;
    RobotShape s;
    s.link = link;
    s.origin = toIsometry(origin);
    switch (g->type) {
      case urdf::Geometry::BOX: {
        const auto& d = static_cast<const urdf::Box&>(*g).dim;
        s.type = RobotShape::Type::kBox;
        s.size = Eigen::Vector3d(d.x, d.y, d.z);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(*g);
        s.type = RobotShape::Type::kCylinder;
        s.size = Eigen::Vector3d(2 * c.radius, 2 * c.radius, c.length);
        break;
      }
      case urdf::Geometry::SPHERE: {
        const double r = static_cast<const urdf::Sphere&>(*g).radius;
        s.type = RobotShape::Type::kSphere;
        s.size = Eigen::Vector3d::Constant(2 * r);
        break;
      }
      default:
        ++out.skipped_meshes_;
        return;
    }
    if (material) s.colour = {material->color.r, material->color.g, material->color.b, material->color.a};
    out.shapes_.push_back(s);
  };
  std::vector<urdf::LinkSharedPtr> links;
  urdf->getLinks(links);
  for (const auto& link : links) {
    if (collision) {
      for (const auto& c : link->collision_array) add(link->name, c->geometry, c->origin, nullptr);
    } else {
      for (const auto& v : link->visual_array) {
        urdf::MaterialSharedPtr m = v->material;
        if (!m && !v->material_name.empty()) m = urdf->getMaterial(v->material_name);
        add(link->name, v->geometry, v->origin, m);
      }
    }
  }
  // Joints in tree order (parents first) from the root.
  std::function<void(const urdf::LinkConstSharedPtr&)> walk = [&](const urdf::LinkConstSharedPtr& link) {
    for (const auto& j : link->child_joints) {
      Joint joint;
      joint.name = j->name;
      joint.parent = j->parent_link_name;
      joint.child = j->child_link_name;
      joint.origin = toIsometry(j->parent_to_joint_origin_transform);
      joint.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
      if (joint.axis.norm() > 0) joint.axis.normalize();
      if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS) joint.kind = Joint::Kind::kRevolute;
      if (j->type == urdf::Joint::PRISMATIC) joint.kind = Joint::Kind::kPrismatic;
      out.joints_.push_back(joint);
      walk(urdf->getLink(joint.child));
    }
  };
  walk(urdf->getRoot());
  *model = std::move(out);
  return true;
}

std::vector<std::string> RobotModel::drawnLinks() const {
  std::set<std::string> links;
  for (const auto& s : shapes_) links.insert(s.link);
  return {links.begin(), links.end()};
}

std::map<std::string, Eigen::Isometry3d> RobotModel::linkPoses(const std::map<std::string, double>& joints) const {
  std::map<std::string, Eigen::Isometry3d> poses{{root_, Eigen::Isometry3d::Identity()}};
  for (const Joint& j : joints_) {
    const auto it = joints.find(j.name);
    const double q = it == joints.end() ? 0.0 : it->second;
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (j.kind == Joint::Kind::kRevolute) motion.linear() = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
    if (j.kind == Joint::Kind::kPrismatic) motion.translation() = q * j.axis;
    poses[j.child] = poses[j.parent] * j.origin * motion;
  }
  return poses;
}

}  // namespace retrieval_viz
