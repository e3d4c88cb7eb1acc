// Can the UR5e side-grasp an object through the cabinet opening? A grasp counts when some IK
// branch reaches it within the joint limits with every link clearing the cabinet walls, and the
// same branch follows the straight insertion back to a pre-grasp with the fingertips outside the
// opening (IK at every step, no joint jumps, walls cleared). Objects are not obstacles here: the
// scene generator checks them separately (insertion corridors).
#pragma once

#include <vector>

#include "retrieval_core/arm_clearance.h"
#include "retrieval_core/side_grasps.h"
#include "retrieval_core/ur5e_model.h"

namespace retrieval_core {

struct ReachabilityParams {
  SideGraspParams grasps;
  std::vector<double> rolls{0.0, M_PI};  // about the approach: camera above / below the gripper
  double wall_clearance = 0.005;         // every link shape this far from the walls
  double pregrasp_margin = 0.02;         // fingertips this far in front of the opening at the pre-grasp
  double insertion_step = 0.04;          // checks along the insertion, metres
  double max_joint_step = 0.5;           // rad between insertion checks: more means another IK branch
};

struct ReachableGrasp {
  GraspCandidate grasp;                  // grasp_in_cabinet includes the roll
  double roll = 0.0;
  Eigen::Isometry3d pregrasp_in_cabinet = Eigen::Isometry3d::Identity();
  JointVector q_grasp = JointVector::Zero();
  JointVector q_pregrasp = JointVector::Zero();
};

// Distance along the approach from the grasp back to the pre-grasp (fingertips outside the opening).
double pregraspDistance(const Eigen::Isometry3d& grasp_in_cabinet, double margin);

// One grasp (grasp frame in the cabinet frame): reachable as described above? Fills `out`.
bool graspReachable(const UR5eModel& model, const Cabinet& cabinet, const Eigen::Isometry3d& grasp_in_cabinet,
                    const ReachabilityParams& params, ReachableGrasp* out = nullptr);

// The reachable side grasps of `object` standing in `cabinet`, in sampleSideGrasps order (each
// candidate once per roll). With first_only the search stops at the first one.
std::vector<ReachableGrasp> reachableSideGrasps(const UR5eModel& model, const Cabinet& cabinet,
                                                const SceneObject& object, const ReachabilityParams& params,
                                                bool first_only = false);

// Some side grasp of scene.objects[index] is reachable (false for a bad index). (No defaulted
// params argument: GCC 12 warns falsely about defaulted temporaries holding vectors.)
bool sideGraspReachable(const Scene& scene, int index, const ReachabilityParams& params,
                        ReachableGrasp* grasp = nullptr);
bool sideGraspReachable(const Scene& scene, int index);

}  // namespace retrieval_core
