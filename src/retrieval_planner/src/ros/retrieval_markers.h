// /retrieval/markers of a retrieval run: V_target's swept cells, the blockers' pick volumes, the
// plan's moves (pick -> place arrows with the object's name) and the views taken (camera arrows,
// coloured by stage). All in the cabinet frame.
#pragma once

#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>

#include "retrieval_planner/pipeline.h"

namespace retrieval_planner {

visualization_msgs::MarkerArray buildRetrievalMarkers(const PipelineResult& result, const std::string& frame,
                                                      const ros::Time& stamp);

}  // namespace retrieval_planner
