// Nodelet shim around OctomapFusionServer (the node is the other one).
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "octomap_fusion_server.h"

namespace octomap_fusion {

class OctomapFusionNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    // Single-threaded handles: the server's callbacks then never run concurrently (it locks anyway).
    server_ = std::make_unique<OctomapFusionServer>(getNodeHandle(), getPrivateNodeHandle());
  }
  std::unique_ptr<OctomapFusionServer> server_;
};

}  // namespace octomap_fusion

PLUGINLIB_EXPORT_CLASS(octomap_fusion::OctomapFusionNodelet, nodelet::Nodelet)
