// Where the simulator puts a cabinet whose scene file gives no `cabinet.pose`.
#include "retrieval_core/scene_file.h"

namespace retrieval_core {

Cabinet defaultCabinetPlacement(Cabinet cabinet) {
  // Opening 0.30 m in front of the base, inner floor 0.05 m above the base. Chosen with
  // retrieval_core_reachability (side grasps at 0.08 m, 1 cm grid): in the largest cabinet
  // (0.9 x 1.2 x 0.55) every position of the middle 60 % of the width is reachable to 0.72 m
  // (80 % of the depth); in the smallest (0.5 x 0.8 x 0.40) to 0.39 m (78 %). Nearer openings
  // lose the smallest cabinets (the top blocks the forearm), farther ones the back of the largest.
  cabinet.x = 0.30;
  cabinet.y = 0.0;
  cabinet.z = 0.05;
  cabinet.yaw = 0.0;
  return cabinet;
}

}  // namespace retrieval_core
