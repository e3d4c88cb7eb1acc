#include "node_watch.h"

#include <ros/master.h>
#include <ros/service.h>

#include <chrono>

namespace retrieval_planner {

namespace {

// The address the master gives for a service ("" when none is registered).
std::string serviceUri(const std::string& service) {
  XmlRpc::XmlRpcValue request, response, payload;
  request[0] = ros::this_node::getName();
  request[1] = service;
  if (!ros::master::execute("lookupService", request, response, payload, false)) return "";
  return payload.getType() == XmlRpc::XmlRpcValue::TypeString ? static_cast<std::string>(payload) : "";
}

}  // namespace

NodeWatch::NodeWatch(std::vector<Watched> nodes, double period, std::function<void(const std::string&)> on_fault)
    : nodes_(std::move(nodes)), period_(period), on_fault_(std::move(on_fault)) {
  for (const Watched& n : nodes_) uris_.push_back(serviceUri(n.service));
  thread_ = std::thread([this] { run(); });
}

NodeWatch::~NodeWatch() {
  stop_ = true;
  thread_.join();
}

std::string NodeWatch::fault() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return fault_;
}

std::string NodeWatch::check(size_t i) const {
  const Watched& n = nodes_[i];
  if (uris_[i].empty()) return n.what + " was not up when the goal started (no " + n.service + ")";
  const std::string uri = serviceUri(n.service);
  if (uri.empty()) return n.what + " vanished mid-goal (" + n.service + " is no longer registered)";
  if (uri != uris_[i]) return n.what + " restarted mid-goal (" + n.service + " moved from " + uris_[i] + " to " + uri + ")";
  // A probe: connects and exchanges headers (blocks while the node is paused, then answers).
  if (!ros::service::exists(n.service, false))
    return n.what + " vanished mid-goal (" + n.service + " at " + uri + " refuses connections)";
  return "";
}

void NodeWatch::run() {
  const auto step = std::chrono::duration<double>(period_);
  while (!stop_ && ros::ok()) {
    for (size_t i = 0; i < nodes_.size() && !stop_; ++i) {
      const std::string why = check(i);
      if (why.empty() || stop_) continue;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        fault_ = why;
      }
      on_fault_(why);
      return;
    }
    const auto until = std::chrono::steady_clock::now() + step;
    while (!stop_ && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace retrieval_planner
