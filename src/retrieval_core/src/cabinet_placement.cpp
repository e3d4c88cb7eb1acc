// Where the simulator puts a cabinet whose scene file gives no `cabinet.pose`.
#include "retrieval_core/scene_file.h"

namespace retrieval_core {

Cabinet defaultCabinetPlacement(Cabinet cabinet) {
  // Opening 0.25 m in front of the base, inner floor 0.15 m above the base. Chosen with
  // retrieval_reach_survey (f_orp's path for the object alone, replayed in the simulator, the issue-9
  // grasp set; soup_can, chips_can, sugar_box, bleach_cleanser, yaw bins 0-90 deg, --kept 1 --no-rrt)
  // as the mount with the largest retrievable share of both cabinet sizes (0.5 x 0.8 x 0.40 and
  // 0.9 x 1.2 x 0.55): over x 0.20-0.35 x z 0.05-0.35 on an 8 cm grid, then x 0.25-0.30 x z 0.10-0.20
  // on a 5 cm grid, here 86.9 % of the small and 88.1 % of the large floor (87.5 % mean; the old
  // 0.30 / 0.05 gave 72.6 % / 80.8 % on the 8 cm grid). A lower floor or a nearer opening loses the
  // small cabinet, a higher floor or a farther opening the back of the large one (README.md).
  cabinet.x = 0.25;
  cabinet.y = 0.0;
  cabinet.z = 0.15;
  cabinet.yaw = 0.0;
  return cabinet;
}

}  // namespace retrieval_core
