// /retrieval/markers of a retrieval run (retrieval_ros's builders, cabinet frame): V_target's swept
// cells and each blocker's pick volume V^i in a colour of its own, the plan's moves (numbered pick ->
// place arrows with the object's name), the views taken as camera frusta coloured by stage (cyan
// IAS/DIAS, orange SAS, magenta FAS) and the last FAS ranking's clusters coloured by score.
#pragma once

#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>

#include "retrieval_core/camera_model.h"
#include "retrieval_planner/pipeline.h"

namespace retrieval_planner {

visualization_msgs::MarkerArray buildRetrievalMarkers(const PipelineResult& result, const std::string& frame,
                                                      const ros::Time& stamp,
                                                      const retrieval_core::CameraIntrinsics& camera);

}  // namespace retrieval_planner
