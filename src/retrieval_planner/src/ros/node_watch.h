// Watches, while a goal runs, the nodes the goal depends on, each through one of its services: a
// node whose service no longer answers (the connection is refused: its process is gone) has
// vanished; one whose service the master now names at another address has restarted (a respawned
// node's world, e.g. the driver's scene, is not the goal's). Either is a fault, reported once with
// the node named. A paused node (its socket still accepts) is neither: the watch waits for it.
#pragma once

#include <ros/ros.h>

#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace retrieval_planner {

class NodeWatch {
 public:
  struct Watched {
    std::string what;     // how messages name it: "the driver /sim"
    std::string service;  // one of its services: "/sim/cabinet"
  };
  // Records each service's address now and checks every `period` s on a thread of its own until
  // destroyed; `on_fault` (called on that thread, at most once) gets the message.
  NodeWatch(std::vector<Watched> nodes, double period, std::function<void(const std::string&)> on_fault);
  ~NodeWatch();
  NodeWatch(const NodeWatch&) = delete;
  NodeWatch& operator=(const NodeWatch&) = delete;

  // The fault's message, "" while none.
  std::string fault() const;

 private:
  void run();
  std::string check(size_t i) const;  // "" while node i is the one seen at the start and answers

  std::vector<Watched> nodes_;
  std::vector<std::string> uris_;  // each service's address at the start ("" when not registered then)
  double period_;
  std::function<void(const std::string&)> on_fault_;
  mutable std::mutex mutex_;
  std::string fault_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace retrieval_planner
