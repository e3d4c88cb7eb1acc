// Where the simulator puts a cabinet whose scene file gives no `cabinet.pose`.
#include "retrieval_core/scene_file.h"

namespace retrieval_core {

Cabinet defaultCabinetPlacement(Cabinet cabinet) {
  // Opening 0.30 m in front of the base, floor level with the base (see README "Reachable region").
  cabinet.x = 0.30;
  cabinet.y = 0.0;
  cabinet.z = 0.0;
  cabinet.yaw = 0.0;
  return cabinet;
}

}  // namespace retrieval_core
