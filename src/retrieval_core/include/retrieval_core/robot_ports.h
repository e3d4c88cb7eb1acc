// The robot as a retrieval drives it (DESIGN.md §3): the arm (ArmBackend) and perception
// (PerceptionBackend: capture + fusion, the fused map and its updates on pick and place). Plain
// interfaces on retrieval_core types, so that their bindings need nothing above this package: the
// in-process one (retrieval_sim_adapters: the simulator and fusion cores) and the action server's
// (the driver's trajectory action and services, the fusion node). ROS-free.
#pragma once

#include <string>

#include "retrieval_core/types.h"
#include "retrieval_core/world_model.h"

namespace retrieval_core {

// Every call either does all of its job or (returning false, `error` set) nothing at all.
class ArmBackend {
 public:
  virtual ~ArmBackend() = default;
  virtual JointVector joints() const = 0;
  // Moves along `path` (straight joint segments between waypoints; the first waypoint is where
  // the arm is). The whole path is checked before the arm moves; a refused path moves nothing.
  virtual bool executePath(const JointPath& path, std::string* error) = 0;
  // Closes the gripper on object `label` (perception label, > 0).
  virtual bool grasp(int label, std::string* error) = 0;
  // Opens the gripper, leaving the held object where it is; `placed` (may be null) receives the
  // pose it stands at, in the cabinet frame.
  virtual bool release(Pose2D* placed, std::string* error) = 0;
};

// Perception never reads ground truth: it sees what the camera sees. On failure `error` says why
// and map() is unchanged.
class PerceptionBackend {
 public:
  virtual ~PerceptionBackend() = default;
  // Brings map() up to date with what perception holds now (a fusion node: the map it published last).
  virtual bool refresh(std::string* error) = 0;
  // Captures at the arm's current pose and fuses the cloud; map() then includes it.
  virtual bool capture(std::string* error) = 0;
  // The fused map: cells and fitted objects (the target flagged once detected).
  virtual const WorldModel& map() const = 0;
  virtual bool reset(std::string* error) = 0;  // everything unobserved again, no objects
  // The object to flag as the target: an object name or a class.
  virtual bool setTarget(const std::string& name_or_class, std::string* error) = 0;
  // Map updates on rearrangement: the object's cells cleared when picked, its model inserted where it was placed.
  virtual bool objectPicked(int label, std::string* error) = 0;
  virtual bool objectPlaced(int label, const Pose2D& pose, std::string* error) = 0;
};

}  // namespace retrieval_core
