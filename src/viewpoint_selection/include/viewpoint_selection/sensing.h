// The sensing loops of paper §III-A over an abstract camera + fusion backend. ROS-free.
//  - IAS: best coverage view, again and again, until the target is detected (view cap). A target
//    glimpsed but not yet seen enough (WorldModel::glimpses) is looked at instead: the next view is
//    the best for the unobserved cells around it, as long as such views add to what is seen of it
//    and until one cannot be reached.
//  - DIAS: best coverage view until the cabinet's coverage reaches a goal (95 %) or the best view
//    predicts less than a minimum gain (cells inside objects are never observable).
//  - pi_rs(region): recursive greedy region-specific sensing.
// In IAS and DIAS, where a failed view ends the search for the target, a view the backend cannot
// reach is chosen anew, up to SensingParams::view_retries coverage views (a view aimed at a glimpse
// is followed by the best coverage view); pi_rs ends at it (its caller senses on
// or plans with what it has, and a retry costs two route plans). Either way the view is refused to
// the selector (ViewpointSource::refuse): neither it nor its neighbours are offered again.
// Tests and the benchmark bind SensingBackend to the simulator and fusion cores (or a fake camera);
// the ROS pipeline binds it to the driver and fusion nodes.
#pragma once

#include <string>
#include <vector>

#include "retrieval_core/world_model.h"
#include "viewpoint_selection/viewpoint_source.h"

namespace viewpoint_selection {

class SensingBackend {
 public:
  virtual ~SensingBackend() = default;
  // Move the arm to v.joints, capture, fuse the capture into map(). False (with a reason) when the
  // motion or capture failed; the map is then unchanged.
  virtual bool moveAndCapture(const Viewpoint& v, std::string* error) = 0;
  virtual const retrieval_core::WorldModel& map() const = 0;
  virtual retrieval_core::JointVector currentJoints() const = 0;
  virtual bool targetDetected() const = 0;
  // After a failed moveAndCapture: true when the view itself could not be reached (no route to it):
  // nothing was captured, and another view may serve instead.
  virtual bool lastViewUnreachable() const { return false; }
};

enum class StopReason {
  kTargetDetected,     // IAS
  kCoverageReached,    // DIAS, pi_rs
  kGainBelowMinimum,   // DIAS: the best reachable view predicts less than min_gain cells
  kNoUsefulView,       // no reachable view gains anything
  kViewCap,            // the view budget is used up
  kBackendFailure,     // moveAndCapture failed
};
const char* stopReasonName(StopReason reason);

struct SensingResult {
  StopReason reason = StopReason::kNoUsefulView;
  std::vector<Viewpoint> views;  // the views taken, in order
  int unreachable = 0;           // IAS, DIAS: views chosen that the backend could not reach (chosen anew)
  double coverage = 0.0;         // cabinet coverage (IAS, DIAS) or region coverage (pi_rs) at the end
  std::string message;
};

struct SensingParams {
  int max_views = 10;            // IAS, DIAS and pi_rs view cap
  double coverage_goal = 0.95;   // DIAS: cabinet coverage; pi_rs: region coverage at which it stops
  double min_gain = 50;          // DIAS: stop when the best predicted gain is below this many cells
  size_t min_region_cluster = 5; // pi_rs: leftover clusters smaller than this are not chased
  int max_depth = 4;             // pi_rs recursion depth
  // IAS, DIAS: views the backend cannot reach after which the selector is asked again (it samples
  // its candidates anew) rather than the loop ending.
  int view_retries = 2;
  // IAS: a glimpsed target is looked at next; the unobserved cells within glimpse_margin of its fit
  // are what such a view looks for (the rest of an object seen in part lies next to the part seen).
  bool aim_at_glimpses = true;
  double glimpse_margin = 0.10;  // m
};

SensingResult runIAS(ViewpointSource& selector, SensingBackend& backend, const SensingParams& params);
SensingResult runDIAS(ViewpointSource& selector, SensingBackend& backend, const SensingParams& params);
// pi_rs: focus on the region's unobserved centroid, take the best region view; if part of it is
// still unobserved, split that part into clusters (region growing) and sense each recursively; a
// branch ends when it is observed, when no reachable view gains anything, or when a view taken for
// it observed none of its cells.
SensingResult regionSensing(ViewpointSource& selector, SensingBackend& backend, const retrieval_core::VoxelSet& region,
                            const SensingParams& params);

}  // namespace viewpoint_selection
