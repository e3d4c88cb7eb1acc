#include "retrieval_viz/marker_store.h"

namespace retrieval_viz {

void MarkerStore::add(const std::string& source, const std::string& frame, const retrieval_ros::MarkerData& marker) {
  sources_[source][{marker.ns, marker.id}] = {frame, marker};
}

void MarkerStore::remove(const std::string& source, const std::string& ns, int id) {
  const auto it = sources_.find(source);
  if (it != sources_.end()) it->second.erase({ns, id});
}

void MarkerStore::clear(const std::string& source) { sources_.erase(source); }

std::vector<const StoredMarker*> MarkerStore::all() const {
  std::vector<const StoredMarker*> out;
  for (const auto& [source, markers] : sources_)
    for (const auto& [key, m] : markers) out.push_back(&m);
  return out;
}

size_t MarkerStore::size() const {
  size_t n = 0;
  for (const auto& [source, markers] : sources_) n += markers.size();
  return n;
}

}  // namespace retrieval_viz
