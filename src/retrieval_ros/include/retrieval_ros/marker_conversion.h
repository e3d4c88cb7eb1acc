// Plain markers (marker_data.h) <-> visualization_msgs: publishing the shells' markers, and
// reading any received MarkerArray for the off-screen renderer.
#pragma once

#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "retrieval_ros/marker_data.h"

namespace retrieval_ros {

visualization_msgs::Marker toMarkerMsg(const MarkerData& marker, const std::string& frame, const ros::Time& stamp);
// A DELETEALL first (each publication replaces the last one whole: markers of objects or views
// that are gone vanish), then every marker as ADD; frame_id and stamp set on all of them.
visualization_msgs::MarkerArray toMarkerArray(const std::vector<MarkerData>& markers, const std::string& frame,
                                              const ros::Time& stamp);

enum class MarkerAction { kAdd, kDelete, kDeleteAll };

// A received marker: its action, and for ADD (= MODIFY) the marker; false with `why` when it
// cannot be used (unknown action or type, a pose that is not finite or has a zero quaternion, or
// anything checkMarker refuses).
bool fromMarkerMsg(const visualization_msgs::Marker& msg, MarkerAction* action, MarkerData* marker, std::string* why);

}  // namespace retrieval_ros
