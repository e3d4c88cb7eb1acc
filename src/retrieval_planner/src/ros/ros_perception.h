// The perception port (retrieval_core::PerceptionBackend) over the running system: a capture is
// /sim/capture after the arm stood still ~settle_time, then fusion's verdict and the map it
// publishes from it; ~reset, ~set_target, ~object_picked and ~object_placed wait for the map fusion
// republishes (a session that plans again after a partial plan must see where the objects went).
// map() is the map fusion published last (tree + objects), read once per call that changes it.
#pragma once

#include <string>

#include "retrieval_core/robot_ports.h"
#include "system_link.h"

namespace retrieval_planner {

struct RosPerceptionOptions {
  // s the arm stands still before a capture: fusion looks the camera pose up in tf at the cloud's
  // stamp, and robot_state_publisher can drop joint states, so without a pause the pose can be
  // interpolated from the last moving state (centimetres off at 4x time scale).
  double settle_time = 0.1;
};

class RosPerception : public retrieval_core::PerceptionBackend {
 public:
  // `link` must outlive the perception.
  RosPerception(SystemLink& link, const RosPerceptionOptions& options) : link_(link), options_(options) {}

  bool refresh(std::string* error) override { return link_.latestMap(&map_, error); }
  bool capture(std::string* error) override;
  const retrieval_core::WorldModel& map() const override { return map_; }
  bool reset(std::string* error) override;
  bool setTarget(const std::string& name_or_class, std::string* error) override;
  bool objectPicked(int label, std::string* error) override;
  bool objectPlaced(int label, const retrieval_core::Pose2D& pose, std::string* error) override;

 private:
  // Runs a fusion call that makes fusion republish its map, then waits for that map and reads it.
  template <class Call>
  bool republished(const std::string& what, Call call, std::string* error);

  SystemLink& link_;
  RosPerceptionOptions options_;
  retrieval_core::WorldModel map_;
};

}  // namespace retrieval_planner
