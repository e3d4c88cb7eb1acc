// The nodes the retrieval server needs, named as a message about a missing one names them: who it
// is and how a user starts it by hand (README, "By hand").
#pragma once

namespace retrieval_planner {

inline constexpr char kDriverHint[] = "the simulator driver (rosrun ur5e_bullet_sim ur5e_bullet_sim_node)";
inline constexpr char kFusionHint[] = "octomap_fusion (rosrun octomap_fusion octomap_fusion_node)";
inline constexpr char kViewpointHint[] =
    "the viewpoint_selection nodelet (rosrun nodelet nodelet standalone viewpoint_selection/ViewpointSelectionNodelet "
    "__name:=viewpoint_selection, or rosrun viewpoint_selection viewpoint_selection_node)";

}  // namespace retrieval_planner
