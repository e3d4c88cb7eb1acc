// The Robotiq 2F-85 parallel gripper as this project models it, and the one rule for "the jaws hold
// this object": used by the planner's grasp set, the simulator's grasp check and the scene
// generator alike, so that a grasp the planner plans is a grasp the simulator accepts.
//
// Grasp frame (TCP): z = approach, y = closing direction of the jaws, between the finger pads.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "retrieval_core/scene.h"

namespace retrieval_core {

struct Gripper2F85 {
  static constexpr double kStroke = 0.085;        // fully open, between the pads
  static constexpr double kJawClearance = 0.004;  // needed each side to close onto an object (76 mm fits)
  static constexpr double kTcpFromFlange = 0.15;  // TCP along the flange axis
  // Finger pads along the approach, relative to the TCP: from kPadBack behind it to kPadTip beyond.
  static constexpr double kPadBack = 0.05;
  static constexpr double kPadTip = 0.015;
  static constexpr double kPadWidth = 0.022;      // across the approach, perpendicular to the closing direction
  static constexpr double kPadThickness = 0.015;
  // The palm (gripper body) ends this far behind the TCP.
  static constexpr double kPalmBehindTcp = 0.05;
  // The pads must overlap the object by this much along the approach to hold it.
  static constexpr double kMinContact = 0.01;
  // The closing direction may tilt this much out of the horizontal (objects stand upright).
  static constexpr double kMaxClosingTilt = 0.26;  // sin(15 deg)

  // Widest object the jaws close on.
  static constexpr double maxWidth() { return kStroke - 2.0 * kJawClearance; }
};

// Extent of an upright object's footprint along the horizontal direction at `angle` (cabinet frame).
double footprintWidthAlong(const SceneObject& object, double angle);
// The narrowest footprint width over all horizontal directions (for messages: "too wide for the jaws").
double narrowestFootprintWidth(const SceneObject& object);

struct JawVerdict {
  bool holds = false;
  double width = 0.0;    // object extent between the jaws (along the closing direction)
  double contact = 0.0;  // length of the pads' centre line inside the object
  std::string why;       // when !holds: what is wrong, with the numbers
};

// Do the jaws at `grasp_in_cabinet` (closing) hold `object` (its pose in the cabinet frame)? The
// closing direction is near horizontal, the object's extent along it fits maxWidth(), and the pads'
// centre line (the TCP from kPadBack behind to kPadTip beyond along the approach) runs at least
// kMinContact inside the object.
JawVerdict jawsHold(const SceneObject& object, const Eigen::Isometry3d& grasp_in_cabinet);

}  // namespace retrieval_core
