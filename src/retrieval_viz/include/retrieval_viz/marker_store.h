// The markers a viewer shows now, per source (topic): ADD puts or replaces (ns, id), DELETE takes
// it away, DELETEALL empties the source, as RViz's MarkerArray display keeps them.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "retrieval_ros/marker_data.h"

namespace retrieval_viz {

struct StoredMarker {
  std::string frame;
  retrieval_ros::MarkerData marker;
};

class MarkerStore {
 public:
  void add(const std::string& source, const std::string& frame, const retrieval_ros::MarkerData& marker);
  void remove(const std::string& source, const std::string& ns, int id);
  void clear(const std::string& source);
  // Every marker of every source, sources in name order and (ns, id) order within each.
  std::vector<const StoredMarker*> all() const;
  size_t size() const;

 private:
  std::map<std::string, std::map<std::pair<std::string, int>, StoredMarker>> sources_;
};

}  // namespace retrieval_viz
