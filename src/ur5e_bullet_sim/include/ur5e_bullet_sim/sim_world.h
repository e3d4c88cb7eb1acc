// The simulated world, ROS-free: the cabinet (floor, back, sides, top) and the objects of a scene as
// Bullet collision objects, the arm's link shapes, a depth + label camera, grasp/release, and
// collision checks of joint paths. The camera sees walls, floor, top, objects and a held object; it
// does NOT see the arm itself (as if the arm were masked out of the depth image).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "retrieval_core/camera_model.h"
#include "retrieval_core/labelled_cloud.h"
#include "retrieval_core/scene.h"
#include "ur5e_bullet_sim/arm_kinematics.h"
#include "ur5e_bullet_sim/camera_noise.h"
#include "ur5e_bullet_sim/depth_image.h"
#include "ur5e_bullet_sim/primitive.h"

namespace ur5e_bullet_sim {

struct GraspResult {
  bool ok = false;
  std::string message;
};

struct ReleaseResult {
  bool ok = false;
  std::string message;
  std::string name;             // the object placed
  retrieval_core::Pose2D pose;  // where, in the cabinet frame
};

struct PathCheckReport {
  bool ok = true;
  int waypoint = -1;  // first waypoint at or after the first colliding configuration (-1 when ok)
  retrieval_core::JointVector q = retrieval_core::JointVector::Zero();  // that configuration
  std::string link;                                                     // arm link (or "held:<object>") that hit ...
  std::string object;  // ... this: an object name or "cabinet_floor", "cabinet_left_wall", ...
  double depth = 0.0;  // penetration depth (m)
  std::string message;
};

// Names of the cabinet parts, as collision reports give them. Left = +y of the cabinet frame.
std::vector<Primitive> cabinetPrimitives(const retrieval_core::Cabinet& cabinet);

// Not thread-safe, not even the const queries (they move scratch Bullet objects): callers serialise.
class SimWorld {
 public:
  // Throws retrieval_core::SceneError when the scene is invalid (validateScene). Starts at arm.home().
  SimWorld(const retrieval_core::Scene& scene, std::shared_ptr<const ArmKinematics> arm);
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  void setJoints(const retrieval_core::JointVector& q);  // a held object moves with the gripper
  const retrieval_core::JointVector& joints() const { return q_; }
  const ArmKinematics& arm() const { return *arm_; }

  // EVALUATION ONLY: the true scene with the objects where they are now (a held object at the
  // floor position under its current pose).
  retrieval_core::Scene scene() const;
  // Everything the camera can see (cabinet parts, objects, a held object), in base_link.
  const std::vector<Primitive>& primitives() const { return primitives_; }
  int heldLabel() const { return held_ < 0 ? 0 : retrieval_core::Scene::labelOf(held_); }

  // The fast camera (analytic ray casting, see ray_caster.h) at the current joints: render() is the
  // exact image, capture() the cloud with the camera noise applied (none by default).
  DepthImage render(const retrieval_core::CameraIntrinsics& k, int threads = 2) const;
  retrieval_core::LabelledCloud capture(const retrieval_core::CameraIntrinsics& k, int threads = 2) const;
  // Noise for every later capture, drawn from a source seeded with `noise.seed` here: the same
  // seed and sequence of captures give the same clouds. Throws std::invalid_argument when
  // validate(noise) fails (the noise then stays as it was).
  void setCameraNoise(const CameraNoise& noise);
  const CameraNoise& cameraNoise() const { return noise_; }
  // The stock baseline: one btCollisionWorld::rayTest (ClosestRayResultCallback) per pixel.
  DepthImage renderWithRayTest(const retrieval_core::CameraIntrinsics& k) const;

  // Attach object `label` rigidly to the grasp frame. Fails (state unchanged) when something is
  // already held, the label is unknown, or the jaws do not hold the object by the project's jaw
  // rule (retrieval_core::jawsHold: closing across it, it fits the stroke, the pads overlap it).
  GraspResult grasp(uint32_t label);
  // Place the held object upright on the floor at its current x, y and yaw. Fails (still held)
  // when nothing is held, or the footprint would leave the cabinet or overlap another object.
  ReleaseResult release();

  // Checks the path (straight lines in joint space between waypoints), interpolated so that no
  // point of the arm moves more than `resolution` metres between two checked configurations.
  // The held object counts as part of the arm. Contacts shallower than kContactTolerance are not
  // collisions (a held object resting on the floor touches it).
  PathCheckReport checkPath(const retrieval_core::JointPath& path, double resolution = 0.005) const;
  // One configuration.
  PathCheckReport checkConfiguration(const retrieval_core::JointVector& q) const;

  static constexpr double kContactTolerance = 1e-3;

 private:
  struct Bullet;
  void updateHeld();
  void setObjectPrimitive(size_t index);

  retrieval_core::Scene scene_;
  std::shared_ptr<const ArmKinematics> arm_;
  retrieval_core::JointVector q_;
  std::vector<Primitive> primitives_;  // cabinet parts first, then objects in scene order
  size_t first_object_ = 0;
  int held_ = -1;  // index into scene_.objects
  CameraNoise noise_;
  mutable retrieval_core::Random noise_random_{0};  // advanced by every noisy capture
  Eigen::Isometry3d grasp_to_object_ = Eigen::Isometry3d::Identity();
  std::unique_ptr<Bullet> bullet_;
};

}  // namespace ur5e_bullet_sim
