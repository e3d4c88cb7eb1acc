// Nodelet shim around ViewpointSelectionServer.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>
#include <stdexcept>

#include "viewpoint_selection_server.h"

namespace viewpoint_selection {

class ViewpointSelectionNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      server_ = std::make_unique<ViewpointSelectionServer>(getMTNodeHandle(), getMTPrivateNodeHandle());
    } catch (const std::invalid_argument& e) {
      NODELET_FATAL("viewpoint_selection: refusing to start: %s", e.what());
    }
  }
  std::unique_ptr<ViewpointSelectionServer> server_;
};

}  // namespace viewpoint_selection

PLUGINLIB_EXPORT_CLASS(viewpoint_selection::ViewpointSelectionNodelet, nodelet::Nodelet)
